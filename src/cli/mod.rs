//! The `jamb` subcommands. Each lives in its own file with its own `Args`
//! and a `run(args) -> anyhow::Result<ExitCode>` function; this file only wires them.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub mod learn;
pub mod map;

/// jamb — a behaviour-tree task executive for home service robots.
#[derive(Debug, Parser)]
#[command(name = "jamb", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Learn door kinematic models (rigid, prismatic, revolute) from handle trajectories.
    Learn(learn::LearnArgs),
    /// Inspect, export and import the semantic map of doors.
    Map(map::MapArgs),
}

/// Runs one parsed command line.
pub fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Learn(args) => learn::run(args),
        Command::Map(args) => map::run(args),
    }
}

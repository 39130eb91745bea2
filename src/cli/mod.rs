//! The `jamb` subcommands. Each lives in its own file with its own `Args`
//! and a `run(args) -> anyhow::Result<ExitCode>` function; this file only wires them.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub mod fk;
pub mod ik;

/// jamb — a behaviour-tree task executive for home service robots.
#[derive(Debug, Parser)]
#[command(name = "jamb", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solve inverse kinematics for a list of pose targets (JSON) and report each case.
    Ik(ik::IkArgs),
    /// Print the forward-kinematics pose of a link for given joint values.
    Fk(fk::FkArgs),
}

/// Runs one parsed command line.
pub fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Ik(args) => ik::run(args),
        Command::Fk(args) => fk::run(args),
    }
}

//! The `jamb` subcommands. Each lives in its own file with its own `Args`
//! and a `run(args) -> anyhow::Result<ExitCode>` function; this file only wires them.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub mod detect;
pub mod perceive;

/// jamb — a behaviour-tree task executive for home service robots.
#[derive(Debug, Parser)]
#[command(name = "jamb", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Estimate door planes, handles and grasp poses from a recorded RGB-D frame.
    Perceive(perceive::PerceiveArgs),
    /// Detect doors and handles in images; with --labels, report per-class AP and mAP.
    Detect(detect::DetectArgs),
}

/// Runs one parsed command line.
pub fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Perceive(args) => perceive::run(args),
        Command::Detect(args) => detect::run(args),
    }
}

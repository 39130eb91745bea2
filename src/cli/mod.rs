//! The `jamb` subcommands. Each lives in its own file with its own `Args`
//! and a `run(args) -> anyhow::Result<ExitCode>` function; this file only wires them.

mod bench;
mod nodes;
pub mod palette;
mod run;
mod sim;
mod test;
mod tree;
mod validate;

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
    /// Check tree files and report every error with file:line:column.
    Validate(validate::ValidateArgs),
    /// Run a tree until it finishes.
    Run(run::RunArgs),
    /// Run scenario files (tree tests with mocked leaves).
    Test(test::TestArgs),
    /// Print a tree as an indented outline.
    Tree(tree::TreeArgs),
    /// List the node kinds with their parameters and ports.
    Nodes(nodes::NodesArgs),
    /// Benchmarks.
    Bench(bench::BenchArgs),
    /// The built-in door world (render what the robot sees).
    Sim(sim::SimArgs),
    /// Solve inverse kinematics for a list of pose targets (JSON) and report each case.
    Ik(ik::IkArgs),
    /// Print the forward-kinematics pose of a link for given joint values.
    Fk(fk::FkArgs),
}

/// Runs one parsed command line.
pub fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Validate(args) => validate::run(args),
        Command::Run(args) => run::run(args),
        Command::Test(args) => test::run(args),
        Command::Tree(args) => tree::run(args),
        Command::Nodes(args) => nodes::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Sim(args) => sim::run(args),
        Command::Ik(args) => ik::run(args),
        Command::Fk(args) => fk::run(args),
    }
}

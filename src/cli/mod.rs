//! The `jamb` subcommands. Each lives in its own file with its own `Args`
//! and a `run(args) -> anyhow::Result<ExitCode>` function; this file only wires them.

mod bench;
mod bench_ros2;
mod call;
mod detect;
mod export_xml;
mod fk;
mod ik;
mod import_xml;
mod init;
mod learn;
mod live;
mod map;
mod nodes;
pub mod palette;
mod perceive;
mod ros2_echo;
mod run;
mod run_progress;
mod schema;
mod serve;
mod serve_ros2;
mod show;
mod sim;
mod sim_node;
mod test;
mod tree;
mod validate;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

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
    /// Write an editable copy of the built-in defaults (config, worlds, trees) to DIR.
    Init(init::InitArgs),
    /// Run scenario files (tree tests with mocked leaves).
    Test(test::TestArgs),
    /// Print a tree as an indented outline.
    Tree(tree::TreeArgs),
    /// List the node kinds with their parameters and ports.
    Nodes(nodes::NodesArgs),
    /// Benchmarks.
    Bench(bench::BenchArgs),
    /// Print the JSON Schema of tree files (for editor completion).
    Schema(schema::SchemaArgs),
    /// Convert a BehaviorTree.CPP v4 XML tree file to jamb YAML.
    ImportXml(import_xml::ImportXmlArgs),
    /// Write a tree file as BehaviorTree.CPP v4 XML for Groot2 (reports what XML cannot say).
    ExportXml(export_xml::ExportXmlArgs),
    /// Draw a run's trace as a self-contained HTML page.
    Show(show::ShowArgs),
    /// The built-in door world (render what the robot sees).
    Sim(sim::SimArgs),
    /// Solve inverse kinematics for a list of pose targets (JSON) and report each case.
    Ik(ik::IkArgs),
    /// Print the forward-kinematics pose of a link for given joint values.
    Fk(fk::FkArgs),
    /// Learn door kinematic models (rigid, prismatic, revolute) from handle trajectories.
    Learn(learn::LearnArgs),
    /// Inspect, export and import the semantic map of doors.
    Map(map::MapArgs),
    /// Estimate door planes, handles and grasp poses from a recorded RGB-D frame.
    Perceive(perceive::PerceiveArgs),
    /// Detect doors and handles in images; with --labels, report per-class AP and mAP.
    Detect(detect::DetectArgs),
    /// Serve missions to a mission layer: the HTTP mission API with --http ADDR, else the
    /// ROS 2 node with the /jamb/run_tree action server on the HSR.
    Serve(serve::ServeArgs),
    /// Start a tree on a running `jamb serve` through /jamb/run_tree.
    Call(call::CallArgs),
    /// The built-in door world as a ROS 2 node with the HSR's topics and actions.
    SimNode(sim_node::SimNodeArgs),
    /// Print the joint states and head clouds the ROS 2 backend decodes.
    Ros2Echo(ros2_echo::Ros2EchoArgs),
}

/// Runs one parsed command line.
pub fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Validate(args) => validate::run(args),
        Command::Run(args) => run::run(args),
        Command::Init(args) => init::run(args),
        Command::Test(args) => test::run(args),
        Command::Tree(args) => tree::run(args),
        Command::Nodes(args) => nodes::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Schema(args) => schema::run(args),
        Command::ImportXml(args) => import_xml::run(args),
        Command::ExportXml(args) => export_xml::run(args),
        Command::Show(args) => show::run(args),
        Command::Ik(args) => ik::run(args),
        Command::Fk(args) => fk::run(args),
        Command::Learn(args) => learn::run(args),
        Command::Map(args) => map::run(args),
        Command::Perceive(args) => perceive::run(args),
        Command::Detect(args) => detect::run(args),
        Command::Sim(args) => sim::run(args),
        Command::Serve(args) => serve::run(args),
        Command::Call(args) => call::run(args),
        Command::SimNode(args) => sim_node::run(args),
        Command::Ros2Echo(args) => ros2_echo::run(args),
    }
}

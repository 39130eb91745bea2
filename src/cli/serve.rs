//! `jamb serve`: run jamb as a node for a mission layer. With the ROS 2 backend this is the
//! `/jamb/run_tree` action server driving the HSR.

use std::path::PathBuf;
use std::process::ExitCode;

use super::serve_ros2;

/// Run jamb as a node a mission layer starts trees through.
#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// The mission configuration (default: config/default.yaml when it exists); its `ros2`
    /// file names the topics, actions and timeouts.
    #[arg(long)]
    pub config: Option<PathBuf>,
}

pub fn run(args: ServeArgs) -> anyhow::Result<ExitCode> {
    serve_ros2::run(args.config)
}

//! `jamb sim-node`: the built-in door world as a ROS 2 node speaking the HSR's topics and
//! actions, for running `jamb serve` against it on one machine.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::backends::ros2::sim_node::{run_sim_node, SimNodeOptions};
use crate::backends::ros2::Ros2Config;
use crate::backends::sim::SimBackend;

/// The built-in door world as a ROS 2 node.
#[derive(Debug, clap::Args)]
pub struct SimNodeArgs {
    /// The world file (default: the built-in default home).
    #[arg(long)]
    pub world: Option<PathBuf>,
    /// The ROS 2 names file (default: config/hsr_ros2.yaml when it exists).
    #[arg(long)]
    pub ros2_config: Option<PathBuf>,
    /// Simulated seconds per wall second.
    #[arg(long, default_value_t = 1.0)]
    pub rate: f64,
    /// Head camera frames per simulated second.
    #[arg(long, default_value_t = 2.0)]
    pub camera_hz: f64,
    /// Stop after this many wall seconds (default: run until Ctrl-C).
    #[arg(long)]
    pub duration: Option<f64>,
}

pub fn run(args: SimNodeArgs) -> anyhow::Result<ExitCode> {
    let mut config = match &args.ros2_config {
        Some(p) => Ros2Config::load(p)?,
        None => Ros2Config::load(crate::mission::MissionConfig::find(None)?.ros2)?,
    };
    config.use_sim_time = true;
    for (name, v) in [("--rate", args.rate), ("--camera-hz", args.camera_hz)] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("{name} must be positive");
        }
    }
    let sim = match &args.world {
        Some(w) => SimBackend::from_file(w).with_context(|| w.display().to_string())?,
        None => SimBackend::default_home()?,
    };
    let options = SimNodeOptions {
        config: config.clone(),
        rate: args.rate,
        tick: 0.01,
        camera_hz: args.camera_hz,
    };
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let local = tokio::task::LocalSet::new();
    eprintln!(
        "jamb sim-node: domain {}{}, {}x real time",
        config.domain_id,
        if config.localhost_only {
            " (127.0.0.1 only)"
        } else {
            ""
        },
        args.rate
    );
    let duration = args.duration;
    local.block_on(&runtime, async move {
        let stop = async move {
            match duration {
                Some(s) => tokio::time::sleep(std::time::Duration::from_secs_f64(s.max(0.0))).await,
                None => {
                    let _ = tokio::signal::ctrl_c().await;
                }
            }
        };
        run_sim_node(sim, options, stop).await
    })?;
    Ok(ExitCode::SUCCESS)
}

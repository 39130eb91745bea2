//! The ROS 2 node behind `jamb serve`: the HSR backend, the executive on it, and the
//! `/jamb/run_tree` action server, until Ctrl-C.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context;

use crate::backends::ros2::context::create_node;
use crate::backends::ros2::{Ros2Backend, Ros2Config};
use crate::frontends::ros2_action::server::{create_run_tree_server, serve_run_tree};
use crate::mission::config::BackendChoice;
use crate::mission::executive::load_detector;
use crate::mission::Executive;

/// Runs the node with the mission configuration at `config`.
pub fn run(config: Option<PathBuf>) -> anyhow::Result<ExitCode> {
    let mission = crate::mission::MissionConfig::find(config.as_deref())?;
    if mission.backend != BackendChoice::Ros2 {
        anyhow::bail!(
            "jamb serve drives the robot over ROS 2: set `backend: ros2` in the mission \
             configuration (and `use_sim_time: true` in its ros2 file for `jamb sim-node`)"
        );
    }
    let ros2 = Ros2Config::load(&mission.ros2)
        .with_context(|| format!("ROS 2 configuration {}", mission.ros2.display()))?;
    let detector = Arc::new(load_detector(&mission)?);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()?;
    let local = tokio::task::LocalSet::new();
    runtime.block_on(local.run_until(async move {
        let backend = Ros2Backend::connect(ros2.clone())?;
        eprintln!(
            "jamb serve: domain {}{}, waiting for the robot ({} s at most)",
            ros2.domain_id,
            if ros2.localhost_only {
                " (127.0.0.1 only)"
            } else {
                ""
            },
            ros2.timeouts.discovery
        );
        if let Err(e) = backend.wait_until_connected(ros2.timeouts.discovery).await {
            eprintln!("jamb serve: no robot data yet ({e}); goals will fail until it arrives");
        }
        let executive = Executive::with_robot(mission, backend.robot(), detector)?;
        let mut node = create_node(
            ros2.domain_id,
            ros2.localhost_only,
            &ros2.namespace,
            &format!("{}_mission", ros2.node_name),
        )?;
        let spinner = node
            .spinner()
            .map_err(|e| anyhow::anyhow!("spinner: {e:?}"))?;
        tokio::spawn(async move {
            let _ = spinner.spin().await;
        });
        let server =
            create_run_tree_server(&mut node, ros2.service_mapping.mapping(), &ros2.run_tree)?;
        eprintln!(
            "jamb serve: {} ready (trees: {})",
            ros2.run_tree.action,
            executive.tree_names().join(", ")
        );
        let serve = serve_run_tree(server, executive, ros2.run_tree.clone());
        tokio::select! {
            _ = serve => {}
            _ = tokio::signal::ctrl_c() => eprintln!("jamb serve: stopping"),
        }
        drop(node);
        anyhow::Ok(())
    }))?;
    Ok(ExitCode::SUCCESS)
}

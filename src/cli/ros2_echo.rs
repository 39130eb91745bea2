//! `jamb ros2-echo`: print what the ROS 2 backend decodes from the HSR's joint states and
//! head cloud (a check of a robot's or another DDS implementation's messages).

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::anyhow;

use crate::backends::ros2::context::{create_node, ros_name};
use crate::backends::ros2::msg::sensor::{JointState, PointCloud2};
use crate::backends::ros2::msg::RosType;
use crate::backends::ros2::{decode_cloud, qos, Ros2Config};

/// Print the decoded joint states and head clouds the ROS 2 backend receives.
#[derive(Debug, clap::Args)]
pub struct Ros2EchoArgs {
    /// The ROS 2 names file (default: config/hsr_ros2.yaml when it exists).
    #[arg(long)]
    pub ros2_config: Option<PathBuf>,
    /// Messages of each topic to print.
    #[arg(long, default_value_t = 1)]
    pub count: usize,
    /// Seconds to wait for them.
    #[arg(long, default_value_t = 20.0)]
    pub timeout: f64,
}

pub fn run(args: Ros2EchoArgs) -> anyhow::Result<ExitCode> {
    let config = match &args.ros2_config {
        Some(p) => Ros2Config::load(p)?,
        None => Ros2Config::load(crate::mission::MissionConfig::find(None)?.ros2)?,
    };
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let done = runtime.block_on(async {
        let mut node = create_node(
            config.domain_id,
            config.localhost_only,
            &config.namespace,
            &format!("{}_echo", config.node_name),
        )?;
        let t = &config.topics;
        let js_topic = node
            .create_topic(
                &ros_name(&t.joint_states)?,
                JointState::type_name(),
                &qos::sensor_data(),
            )
            .map_err(|e| anyhow!("{e:?}"))?;
        let joints = node
            .create_subscription::<JointState>(&js_topic, Some(qos::sensor_data()))
            .map_err(|e| anyhow!("{e:?}"))?;
        let cloud_topic = node
            .create_topic(
                &ros_name(&t.cloud)?,
                PointCloud2::type_name(),
                &qos::sensor_data(),
            )
            .map_err(|e| anyhow!("{e:?}"))?;
        let clouds = node
            .create_subscription::<PointCloud2>(&cloud_topic, Some(qos::sensor_data()))
            .map_err(|e| anyhow!("{e:?}"))?;
        let (mut n_joints, mut n_clouds) = (0, 0);
        let mut out = std::io::stdout();
        let echo = async {
            while n_joints < args.count || n_clouds < args.count {
                tokio::select! {
                    Ok((m, _)) = joints.async_take(), if n_joints < args.count => {
                        n_joints += 1;
                        let pairs: Vec<String> = m
                            .name
                            .iter()
                            .zip(&m.position)
                            .map(|(n, p)| format!("{n}={p:.4}"))
                            .collect();
                        let _ = writeln!(out, "joint_states: {} joints: {}", m.name.len(), pairs.join(" "));
                    }
                    Ok((m, _)) = clouds.async_take(), if n_clouds < args.count => {
                        n_clouds += 1;
                        match decode_cloud(&m) {
                            Ok(c) => {
                                let first = c.points.iter().position(|p| p[0].is_finite());
                                let _ = writeln!(
                                    out,
                                    "cloud: {}x{} {} valid of {}; first valid {:?} colour {:?}",
                                    c.width,
                                    c.height,
                                    c.valid_count(),
                                    c.points.len(),
                                    first.map(|i| c.points[i]),
                                    first.and_then(|i| c.colours.as_ref().map(|k| k[i]))
                                );
                            }
                            Err(e) => {
                                let _ = writeln!(out, "cloud: cannot decode: {e}");
                            }
                        }
                    }
                }
            }
        };
        let finished = tokio::time::timeout(Duration::from_secs_f64(args.timeout), echo)
            .await
            .is_ok();
        anyhow::Ok(finished)
    })?;
    if !done {
        eprintln!(
            "ros2-echo: timed out before {} message(s) of each topic",
            args.count
        );
    }
    Ok(if done {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

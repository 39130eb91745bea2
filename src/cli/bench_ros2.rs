//! `jamb bench ros2`: PointCloud2 decoding of a 640×480 organized cloud, DDS discovery of
//! an action server, and action round trips (goal sent to result received) between two
//! nodes of this process over 127.0.0.1.

use std::time::{Duration, Instant};

use anyhow::anyhow;
use futures::FutureExt;
use ros2_client::action::GoalEndStatus;
use ros2_client::dds::rustdds::cdr_encoding;
use ros2_client::ServiceMapping;

use crate::backends::ros2::action_serve::{serve_action, Start};
use crate::backends::ros2::cloud_encode::encode_cloud;
use crate::backends::ros2::config::RunTreeConfig;
use crate::backends::ros2::context::create_node;
use crate::backends::ros2::decode_cloud;
use crate::backends::ros2::msg::jamb::{RunTreeGoal, RunTreeResult};
use crate::backends::ros2::msg::sensor::PointCloud2;
use crate::backends::ros2::msg::std_msgs::Header;
use crate::frontends::ros2_action::client::{call_run_tree, create_run_tree_client, CallOptions};
use crate::frontends::ros2_action::server::create_run_tree_server;

/// `(median, p99, max)` of durations in milliseconds.
fn stats(mut ms: Vec<f64>) -> (f64, f64, f64) {
    ms.sort_by(f64::total_cmp);
    let at = |q: f64| ms[((ms.len() as f64 - 1.0) * q).round() as usize];
    (at(0.5), at(0.99), ms[ms.len() - 1])
}

/// Decodes a synthetic 640×480 cloud (`x y z rgb`, 16-byte points, 5 % no return).
fn bench_decode(repeats: usize) -> anyhow::Result<()> {
    let (w, h) = (640u32, 480u32);
    let n = (w * h) as usize;
    let points: Vec<[f32; 3]> = (0..n)
        .map(|i| {
            if i % 20 == 0 {
                [f32::NAN; 3]
            } else {
                let (u, v) = ((i % w as usize) as f32, (i / w as usize) as f32);
                [(u - 320.0) / 500.0, (v - 240.0) / 500.0, 1.5]
            }
        })
        .collect();
    let colours = vec![[90u8, 120, 150]; n];
    let msg = encode_cloud(Header::new(0.0, "camera"), w, h, &points, &colours);
    let mut times = Vec::with_capacity(repeats);
    let mut valid = 0;
    for _ in 0..repeats {
        let t = Instant::now();
        let c = decode_cloud(&msg).map_err(|e| anyhow!("{e}"))?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
        valid = c.valid_count();
    }
    let (median, p99, max) = stats(times);
    println!(
        "pointcloud2_decode_640x480: median {median:.2} ms, p99 {p99:.2} ms, max {max:.2} ms \
         ({repeats} runs, {valid} valid points, {} bytes)",
        msg.data.len()
    );
    // What a subscriber does with each sample: the CDR bytes off the wire into the message,
    // then the message into a cloud.
    let wire = cdr_encoding::to_vec::<_, byteorder::LittleEndian>(&msg)?;
    let mut times = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let t = Instant::now();
        let (received, _) =
            cdr_encoding::from_bytes::<PointCloud2, byteorder::LittleEndian>(&wire)?;
        decode_cloud(&received).map_err(|e| anyhow!("{e}"))?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let (median, p99, max) = stats(times);
    println!(
        "pointcloud2_from_cdr_640x480 (CDR bytes -> message -> cloud): median {median:.2} ms, \
         p99 {p99:.2} ms, max {max:.2} ms ({repeats} runs)"
    );
    Ok(())
}

/// Discovery time and round trips against a trivial RunTree server in this process.
fn bench_action(round_trips: usize, domain: u16) -> anyhow::Result<()> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let local = tokio::task::LocalSet::new();
    local.block_on(&runtime, async {
        let mut server_node = create_node(domain, true, "/", "jamb_bench_server")?;
        let server = create_run_tree_server(
            &mut server_node,
            ServiceMapping::Enhanced,
            &RunTreeConfig::default(),
        )?;
        let spinner = server_node.spinner().map_err(|e| anyhow!("{e:?}"))?;
        tokio::task::spawn_local(async move {
            let _ = spinner.spin().await;
        });
        let done = || RunTreeResult {
            success: true,
            ..Default::default()
        };
        tokio::task::spawn_local(serve_action(
            server,
            move |_goal: RunTreeGoal| {
                Start::Run(async move { (GoalEndStatus::Succeeded, done()) }.boxed_local())
            },
            RunTreeResult::default,
            RunTreeResult::default,
        ));
        let mut client_node = create_node(domain, true, "/", "jamb_bench_client")?;
        let client =
            create_run_tree_client(&mut client_node, ServiceMapping::Enhanced, "/jamb/run_tree")?;
        let spinner = client_node.spinner().map_err(|e| anyhow!("{e:?}"))?;
        tokio::task::spawn_local(async move {
            let _ = spinner.spin().await;
        });
        let mut totals = Vec::with_capacity(round_trips);
        let mut accepts = Vec::with_capacity(round_trips);
        let mut discovery = None;
        for i in 0..round_trips + 1 {
            let outcome = call_run_tree(
                &client_node,
                &client,
                RunTreeGoal::default(),
                CallOptions {
                    discovery_timeout: 30.0,
                    result_timeout: 10.0,
                    cancel_when: None,
                    on_feedback: None,
                },
            )
            .await?;
            if i == 0 {
                // The first call includes discovery and DDS warm-up.
                discovery = Some(outcome.discovery_seconds);
                continue;
            }
            totals.push(outcome.total_seconds * 1e3);
            accepts.push(outcome.accept_seconds * 1e3);
        }
        println!(
            "discovery (client created -> goal and result services matched): {:.3} s",
            discovery.unwrap_or(f64::NAN)
        );
        let (m, p, x) = stats(accepts);
        println!("action_goal_accept: median {m:.2} ms, p99 {p:.2} ms, max {x:.2} ms");
        let (m, p, x) = stats(totals);
        println!(
            "action_round_trip (goal sent -> result received): median {m:.2} ms, p99 {p:.2} ms, \
             max {x:.2} ms ({round_trips} goals)"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
        anyhow::Ok(())
    })
}

/// Runs every ROS 2 measurement.
pub fn run(repeats: usize, round_trips: usize, domain: u16) -> anyhow::Result<()> {
    bench_decode(repeats.max(1))?;
    bench_action(round_trips.max(1), domain)
}

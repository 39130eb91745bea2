//! HTTP mission API under load, loopback only: `open_door` missions on the default home
//! while clients hammer `GET /v1/missions/{id}`; prints the request count, p50/p99 latency,
//! and each mission's outcome, robot time and ticks next to the same mission run without
//! load (the simulator is deterministic, so an unaffected mission repeats exactly).
//!
//! Run with `cargo bench --bench http` (`-- SECONDS CLIENTS`, default 5 s of load, 4 clients).

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use jamb::backends::sim::SimBackend;
use jamb::frontends::http::{HttpServer, Settings};
use jamb::mission::{DetectorChoice, Executive, MissionConfig};
use jamb::perception::geometric_detector::GeometricDetectorParams;
use jamb::skills::DoorDetector;
use serde_json::{json, Value};

fn executive(data: &Path) -> Arc<Executive> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let _ = std::fs::remove_dir_all(data);
    let mut config = MissionConfig::defaults_in(root);
    config.detector = DetectorChoice::Geometric;
    config.data_dir = Some(data.to_path_buf());
    let detector = Arc::new(DoorDetector::Geometric(GeometricDetectorParams::default()));
    let sim = SimBackend::default_home().unwrap();
    Arc::new(Executive::with_robot(config, sim.robot(), detector).unwrap())
}

fn settings() -> Settings {
    Settings {
        bind: SocketAddr::from(([127, 0, 0, 1], 0)),
        token: None,
        allow_preempt: false,
        body_limit_bytes: 16 * 1024,
    }
}

/// What a finished mission reported.
#[derive(Debug, Clone, PartialEq)]
struct Outcome {
    outcome: String,
    robot_time_s: f64,
    ticks: u64,
    wall_s: f64,
}

/// Starts `open_door` on a fresh robot; with `clients` > 0 they hammer the mission's
/// status until it ends. Returns the mission's outcome and every request's latency (s).
async fn episode(data: &Path, clients: usize) -> (Outcome, Vec<f64>) {
    let server = HttpServer::start(executive(data), settings())
        .await
        .unwrap();
    let base = format!("http://{}", server.addr());
    let client = reqwest::Client::new();
    let started: Value = client
        .post(format!("{base}/v1/missions"))
        .json(&json!({ "tree": "open_door" }))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let url = format!("{base}/v1/missions/{}", started["id"].as_str().unwrap());
    let done = Arc::new(AtomicBool::new(false));
    let mut tasks = Vec::new();
    for _ in 0..clients {
        let (client, url, done) = (reqwest::Client::new(), url.clone(), done.clone());
        tasks.push(tokio::spawn(async move {
            let mut latencies = Vec::new();
            while !done.load(Ordering::Relaxed) {
                let t = Instant::now();
                let view: Value = client.get(&url).send().await.unwrap().json().await.unwrap();
                latencies.push(t.elapsed().as_secs_f64());
                if view["status"] != "running" {
                    done.store(true, Ordering::Relaxed);
                }
            }
            latencies
        }));
    }
    let view = loop {
        let view: Value = client.get(&url).send().await.unwrap().json().await.unwrap();
        if view["status"] != "running" {
            break view;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    done.store(true, Ordering::Relaxed);
    let mut latencies = Vec::new();
    for t in tasks {
        latencies.extend(t.await.unwrap());
    }
    let report = &view["report"];
    let outcome = Outcome {
        outcome: report["outcome"].as_str().unwrap_or("none").to_string(),
        robot_time_s: report["robot_time_s"].as_f64().unwrap_or(f64::NAN),
        ticks: report["ticks"].as_u64().unwrap_or(0),
        wall_s: report["duration_s"].as_f64().unwrap_or(f64::NAN),
    };
    server.shutdown().await;
    (outcome, latencies)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    percentile(&v, 0.5)
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let seconds: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(5.0);
    let clients: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(4);
    let data: PathBuf =
        std::env::temp_dir().join(format!("jamb-bench-http-{}", std::process::id()));
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let mut quiet_runs = Vec::new();
        for _ in 0..3 {
            quiet_runs.push(episode(&data, 0).await.0);
        }
        let quiet = quiet_runs[0].clone();
        let quiet_wall = median(quiet_runs.iter().map(|o| o.wall_s).collect());
        println!(
            "without load: {} in {:.1} s robot time, {} ticks; median wall of 3 runs {:.3} s",
            quiet.outcome, quiet.robot_time_s, quiet.ticks, quiet_wall
        );
        let mut latencies = Vec::new();
        let mut loaded = Vec::new();
        let mut hammered = 0.0;
        while hammered < seconds && loaded.len() < 200 {
            let (outcome, l) = episode(&data, clients).await;
            hammered += outcome.wall_s.max(0.0);
            latencies.extend(l);
            loaded.push(outcome);
        }
        latencies.sort_by(f64::total_cmp);
        let n = latencies.len();
        let succeeded = loaded.iter().filter(|o| o.outcome == "success").count();
        let same = loaded
            .iter()
            .filter(|o| o.robot_time_s == quiet.robot_time_s && o.ticks == quiet.ticks)
            .count();
        println!(
            "under load: {clients} clients, {n} GET /v1/missions/{{id}} in {hammered:.2} s of missions ({:.0} req/s)",
            n as f64 / hammered
        );
        if n > 0 {
            println!(
                "latency: p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms",
                percentile(&latencies, 0.5) * 1e3,
                percentile(&latencies, 0.99) * 1e3,
                latencies[n - 1] * 1e3
            );
        }
        println!(
            "missions under load: {succeeded}/{} succeeded, {same}/{} with the unloaded run's robot time and ticks; median wall {:.3} s (unloaded {:.3} s)",
            loaded.len(),
            loaded.len(),
            median(loaded.iter().map(|o| o.wall_s).collect()),
            quiet_wall
        );
    });
    let _ = std::fs::remove_dir_all(&data);
}

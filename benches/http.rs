//! HTTP mission API under load, loopback only: the same mission (`open_door` on the default
//! home, the simulator paced at wall-clock speed as `jamb serve --realtime` runs it) first
//! without clients, then while CLIENTS clients each poll every read route (the missions
//! list, the mission, `/healthz`, `/metrics`, `/v1/trees`, `/v1/doors`) and hold the
//! mission's event stream (SSE) open. Prints, side by side, the tree's tick period (wall
//! time between root ticks: p50, p99, max, as the server measured it), the mission's
//! outcome, robot time and ticks, then the requests' count and latency (p50, p99, max) per
//! route and the trace events each stream received.
//!
//! Run with `cargo bench --bench http` (`-- CLIENTS INTERVAL_MS TREE`; default 50 clients,
//! each sending its next request 100 ms after the last answer; `0` polls without pause).

use std::collections::BTreeMap;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use futures::StreamExt;
use jamb::backends::sim::SimBackend;
use jamb::frontends::http::{HttpServer, Settings};
use jamb::mission::{DetectorChoice, Executive, MissionConfig};
use jamb::perception::geometric_detector::GeometricDetectorParams;
use jamb::skills::DoorDetector;
use serde_json::{json, Value};

/// The read routes every client polls in turn (`{id}` is the mission's).
const ROUTES: [&str; 6] = [
    "/v1/missions",
    "/v1/missions/{id}",
    "/healthz",
    "/metrics",
    "/v1/trees",
    "/v1/doors",
];

/// A fresh default home, paced at wall-clock speed, with its semantic map in `data`.
fn executive(data: &Path) -> Arc<Executive> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let _ = std::fs::remove_dir_all(data);
    let mut config = MissionConfig::defaults_in(root);
    config.detector = DetectorChoice::Geometric;
    config.data_dir = Some(data.to_path_buf());
    let detector = Arc::new(DoorDetector::Geometric(GeometricDetectorParams::default()));
    let sim = SimBackend::default_home().unwrap();
    sim.pace_at_wall_speed();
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

/// What one mission reported, and what its clients saw.
#[derive(Debug, Default)]
struct Run {
    outcome: String,
    robot_time_s: f64,
    ticks: u64,
    tick_period: Value,
    /// Request latencies (s) by route.
    latencies: BTreeMap<&'static str, Vec<f64>>,
    failed_requests: usize,
    /// Trace events each event stream received.
    streamed: Vec<usize>,
}

/// One client: polls every read route in turn until `done`.
async fn poller(
    base: String,
    id: String,
    interval: Duration,
    done: Arc<AtomicBool>,
) -> (BTreeMap<&'static str, Vec<f64>>, usize) {
    let client = reqwest::Client::new();
    let mut latencies: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
    let mut failed = 0;
    let mut k = 0;
    while !done.load(Ordering::Relaxed) {
        let route = ROUTES[k % ROUTES.len()];
        k += 1;
        let url = format!("{base}{}", route.replace("{id}", &id));
        let t = Instant::now();
        let ok = match client.get(&url).send().await {
            Ok(r) if r.status().is_success() => r.bytes().await.is_ok(),
            _ => false,
        };
        if ok {
            latencies
                .entry(route)
                .or_default()
                .push(t.elapsed().as_secs_f64());
        } else {
            failed += 1;
        }
        if !interval.is_zero() {
            tokio::time::sleep(interval).await;
        }
    }
    (latencies, failed)
}

/// One event stream, read to its end; the trace events it carried.
async fn stream(url: String) -> usize {
    let Ok(response) = reqwest::Client::new().get(&url).send().await else {
        return 0;
    };
    let mut body = response.bytes_stream();
    let (mut events, mut text) = (0, String::new());
    while let Some(Ok(chunk)) = body.next().await {
        text.push_str(&String::from_utf8_lossy(&chunk));
        while let Some(end) = text.find("\n\n") {
            let event: String = text.drain(..end + 2).collect();
            if event.contains("event: trace") {
                events += 1;
            } else if event.contains("event: end") {
                return events;
            }
        }
    }
    events
}

/// Runs `tree` on a fresh robot with `clients` pollers and streams.
async fn episode(data: &Path, tree: &str, clients: usize, interval: Duration) -> Run {
    let server = HttpServer::start(executive(data), settings())
        .await
        .unwrap();
    let base = format!("http://{}", server.addr());
    let client = reqwest::Client::new();
    let started: Value = client
        .post(format!("{base}/v1/missions"))
        .json(&json!({ "tree": tree }))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let id = started["id"].as_str().unwrap().to_string();
    let done = Arc::new(AtomicBool::new(false));
    let mut pollers = Vec::new();
    let mut streams = Vec::new();
    for _ in 0..clients {
        pollers.push(tokio::spawn(poller(
            base.clone(),
            id.clone(),
            interval,
            done.clone(),
        )));
        streams.push(tokio::spawn(stream(format!(
            "{base}/v1/missions/{id}/events"
        ))));
    }
    let view = loop {
        let view: Value = client
            .get(format!("{base}/v1/missions/{id}"))
            .send()
            .await
            .unwrap()
            .json()
            .await
            .unwrap();
        if view["status"] != "running" {
            break view;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    };
    done.store(true, Ordering::Relaxed);
    let mut run = Run::default();
    for p in pollers {
        let (latencies, failed) = p.await.unwrap();
        for (route, l) in latencies {
            run.latencies.entry(route).or_default().extend(l);
        }
        run.failed_requests += failed;
    }
    for s in streams {
        run.streamed.push(s.await.unwrap());
    }
    let report = &view["report"];
    run.outcome = report["outcome"].as_str().unwrap_or("none").to_string();
    run.robot_time_s = report["robot_time_s"].as_f64().unwrap_or(f64::NAN);
    run.ticks = report["ticks"].as_u64().unwrap_or(0);
    run.tick_period = view["tick_period"].clone();
    server.shutdown().await;
    run
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn ms(v: &Value, key: &str) -> String {
    v[key].as_f64().map_or("-".into(), |x| format!("{x:.2}"))
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let clients: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(50);
    let interval_ms: u64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(100);
    let tree = args.get(2).cloned().unwrap_or_else(|| "open_door".into());
    let interval = Duration::from_millis(interval_ms);
    let data: PathBuf =
        std::env::temp_dir().join(format!("jamb-bench-http-{}", std::process::id()));
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let quiet = episode(&data, &tree, 0, interval).await;
        let loaded = episode(&data, &tree, clients, interval).await;
        println!(
            "`{tree}`, simulator paced at wall speed; load: {clients} clients, each polling the read routes every {interval_ms} ms after the last answer, plus one event stream each"
        );
        println!("| run | outcome | robot time (s) | ticks | tick period p50 (ms) | p99 (ms) | max (ms) |");
        println!("|---|---|---|---|---|---|---|");
        for (name, run) in [("without load", &quiet), ("under load", &loaded)] {
            println!(
                "| {name} | {} | {:.1} | {} | {} | {} | {} |",
                run.outcome,
                run.robot_time_s,
                run.ticks,
                ms(&run.tick_period, "p50_ms"),
                ms(&run.tick_period, "p99_ms"),
                ms(&run.tick_period, "max_ms"),
            );
        }
        println!();
        println!("| route | requests | p50 (ms) | p99 (ms) | max (ms) |");
        println!("|---|---|---|---|---|");
        let mut all = Vec::new();
        for (route, mut l) in loaded.latencies.clone() {
            l.sort_by(f64::total_cmp);
            println!(
                "| GET {route} | {} | {:.2} | {:.2} | {:.2} |",
                l.len(),
                percentile(&l, 0.5) * 1e3,
                percentile(&l, 0.99) * 1e3,
                l[l.len() - 1] * 1e3
            );
            all.extend(l);
        }
        all.sort_by(f64::total_cmp);
        if !all.is_empty() {
            println!(
                "| all | {} | {:.2} | {:.2} | {:.2} |",
                all.len(),
                percentile(&all, 0.5) * 1e3,
                percentile(&all, 0.99) * 1e3,
                all[all.len() - 1] * 1e3
            );
        }
        let streamed = &loaded.streamed;
        println!(
            "failed requests: {}; event streams: {}, trace events each: min {}, max {}",
            loaded.failed_requests,
            streamed.len(),
            streamed.iter().min().copied().unwrap_or(0),
            streamed.iter().max().copied().unwrap_or(0)
        );
    });
    let _ = std::fs::remove_dir_all(&data);
}

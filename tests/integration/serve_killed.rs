//! `jamb serve --http` killed with SIGKILL mid-mission loses nothing: the restarted server
//! reports the killed mission as `interrupted` (with how far it got), the semantic map
//! passes SQLite's integrity check, and a new mission runs to success. The same for a
//! goal of the ROS 2 server, and for a mission started over MQTT (the restarted bridge
//! publishes it `interrupted` on its retained mission topic).
//!
//! The real binary runs on a scratch data directory and a free port, on the built-in
//! simulator (unpaced, so the missions take little wall time).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use jamb::semantic_map::SemanticMap;
use serde_json::{json, Value};

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("serve_killed_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("trees")).unwrap();
    dir
}

/// A configuration of the project's robot, trees and skills, the geometric detector, the
/// `keep_moving` tree and the semantic map in `dir/data`.
fn config_in(dir: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::write(
        dir.join("trees/keep_moving.yaml"),
        crate::sim_support::KEEP_MOVING,
    )
    .unwrap();
    let at = |p: &str| root.join(p).display().to_string();
    let config = json!({
        "backend": "sim",
        "world": at("config/worlds/default.yaml"),
        "urdf": at("urdf/hsrb.urdf"),
        "detector": "geometric",
        "data_dir": dir.join("data").display().to_string(),
        "trees": [at("trees"), dir.join("trees").display().to_string()],
        "skills": at("skills"),
        "learning": at("config/learning.yaml"),
        "ros2": at("config/hsr_ros2.yaml"),
    });
    let path = dir.join("config.yaml");
    // JSON is YAML.
    std::fs::write(&path, config.to_string()).unwrap();
    path
}

/// A running `jamb serve --http 127.0.0.1:0` and its address.
struct Server {
    child: Child,
    base: String,
}

impl Server {
    fn start(config: &Path) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_jamb"))
            .args(["serve", "--http", "127.0.0.1:0", "--config"])
            .arg(config)
            .env_remove("JAMB_DATA_DIR")
            .env_remove("JAMB_HTTP_TOKEN")
            .env_remove("JAMB_CONFIG")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("jamb serve starts");
        let stderr = child.stderr.take().unwrap();
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                let _ = tx.send(line);
            }
        });
        let deadline = Instant::now() + Duration::from_secs(60);
        let mut seen = Vec::new();
        while Instant::now() < deadline {
            match rx.recv_timeout(Duration::from_millis(200)) {
                Ok(line) => {
                    if let Some(addr) = line.strip_prefix("mission API on http://") {
                        let base = format!("http://{}", addr.trim_end_matches('/'));
                        // The rest of its log is not needed; keep the pipe drained.
                        std::thread::spawn(move || for _ in rx {});
                        return Server { child, base };
                    }
                    seen.push(line);
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {}
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        let _ = child.kill();
        let _ = child.wait();
        panic!(
            "jamb serve did not announce its address:\n{}",
            seen.join("\n")
        );
    }

    /// SIGKILL: no handler runs, nothing is flushed or cancelled.
    fn kill(mut self) {
        self.child.kill().unwrap();
        self.child.wait().unwrap();
    }

    async fn get(&self, client: &reqwest::Client, path: &str) -> Value {
        let response = client
            .get(format!("{}{path}", self.base))
            .send()
            .await
            .unwrap();
        assert!(response.status().is_success(), "GET {path}: {response:?}");
        response.json().await.unwrap()
    }

    async fn start_mission(&self, client: &reqwest::Client, body: Value) -> String {
        let response = client
            .post(format!("{}/v1/missions", self.base))
            .json(&body)
            .send()
            .await
            .unwrap();
        assert_eq!(response.status(), reqwest::StatusCode::ACCEPTED);
        let started: Value = response.json().await.unwrap();
        started["id"].as_str().unwrap().to_string()
    }

    /// Polls a mission until `done` holds for its view (at most 30 s).
    async fn wait_for(
        &self,
        client: &reqwest::Client,
        id: &str,
        done: impl Fn(&Value) -> bool,
    ) -> Value {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            let view = self.get(client, &format!("/v1/missions/{id}")).await;
            if done(&view) {
                return view;
            }
            assert!(Instant::now() < deadline, "mission {id}: {view}");
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_mission_killed_with_its_server_is_reported_interrupted_after_a_restart() {
    let dir = scratch("http");
    let config = config_in(&dir);
    let client = reqwest::Client::builder()
        .timeout(Duration::from_secs(20))
        .build()
        .unwrap();

    let server = Server::start(&config);
    let id = server
        .start_mission(&client, json!({ "tree": "keep_moving" }))
        .await;
    let running = server
        .wait_for(&client, &id, |v| {
            v["status"] == "running" && v["ticks"].as_u64() > Some(0)
        })
        .await;
    assert_eq!(running["tree"], "keep_moving");
    // Long enough for the running record to be refreshed with its progress once.
    tokio::time::sleep(Duration::from_millis(1300)).await;
    assert_eq!(
        server.get(&client, &format!("/v1/missions/{id}")).await["status"],
        "running"
    );
    server.kill();

    let server = Server::start(&config);
    let view = server.get(&client, &format!("/v1/missions/{id}")).await;
    assert_eq!(view["status"], "interrupted", "{view}");
    assert_eq!(view["tree"], "keep_moving");
    assert!(
        view["ticks"].as_u64() > Some(0),
        "its last progress: {view}"
    );
    assert!(
        view["finished_unix"].as_i64() >= view["started_unix"].as_i64(),
        "last seen: {view}"
    );
    assert!(view["report"].is_null(), "{view}");
    assert!(view["error"].as_str().unwrap().contains("interrupted"));
    let list = server.get(&client, "/v1/missions").await;
    let listed: Vec<&Value> = list["missions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["id"] == id.as_str())
        .collect();
    assert_eq!(listed.len(), 1, "{list}");
    assert_eq!(listed[0]["status"], "interrupted");
    let events = client
        .get(format!("{}/v1/missions/{id}/events", server.base))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(events.contains("\"interrupted\""), "{events}");

    // Readers may open the map while the server has it (WAL).
    let map = SemanticMap::open_in(dir.join("data")).unwrap();
    map.integrity_check().unwrap();
    assert_eq!(
        map.mission(&id).unwrap().map(|m| m.outcome),
        Some("interrupted".into())
    );
    drop(map);

    let next = server
        .start_mission(
            &client,
            json!({ "tree": "keep_moving", "params": { "cycles": 2 } }),
        )
        .await;
    let done = server
        .wait_for(&client, &next, |v| v["status"] != "running")
        .await;
    assert_eq!(done["status"], "success", "{done}");
    assert_eq!(
        server.get(&client, &format!("/v1/missions/{id}")).await["status"],
        "interrupted"
    );
    drop(server);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The ROS 2 server: `jamb serve` killed with SIGKILL mid-goal, restarted on the same data
/// directory, marks the goal's mission interrupted; the map is whole and a new goal
/// succeeds.
#[test]
fn a_goal_killed_with_the_ros2_server_is_marked_interrupted_after_a_restart() {
    use super::ros2_support::{
        options, private_domain, serve, setup, sim_node, try_call as call, turn,
    };
    use jamb::backends::ros2::msg::jamb::RunTreeGoal;

    let _turn = turn();
    let dir = setup("killed");
    std::fs::create_dir_all(dir.join("trees")).unwrap();
    std::fs::write(
        dir.join("trees/keep_moving.yaml"),
        crate::sim_support::KEEP_MOVING,
    )
    .unwrap();
    let mission = std::fs::read_to_string(dir.join("mission.yaml")).unwrap();
    let mission = mission.replacen(
        "trees: [",
        &format!("trees: [{}, ", dir.join("trees").display()),
        1,
    );
    std::fs::write(dir.join("mission.yaml"), mission).unwrap();
    let domain = private_domain(9);
    let _sim = sim_node(&dir, domain, 5.0);

    let server = std::rc::Rc::new(std::cell::RefCell::new(Some(serve(&dir, domain))));
    let killer = server.clone();
    let mut first_feedback: Option<Instant> = None;
    let mut opts = options(5.0);
    // Kill once the goal has run for over a second (its record refreshed at least once).
    opts.on_feedback = Some(Box::new(move |_| {
        let first = *first_feedback.get_or_insert_with(Instant::now);
        if first.elapsed() > Duration::from_millis(1500) {
            // Dropping the child kills it with SIGKILL.
            killer.borrow_mut().take();
        }
    }));
    let goal = |params: &str| RunTreeGoal {
        tree: "keep_moving".into(),
        main: String::new(),
        params_yaml: params.into(),
    };
    let killed = call(domain, goal(""), opts);
    let log = server
        .borrow()
        .as_ref()
        .map(|s| s.stderr_text())
        .unwrap_or_default();
    assert!(
        server.borrow().is_none(),
        "the server was never killed: {killed:?}\n{log}"
    );
    assert!(killed.is_err(), "{killed:?}");
    let before = std::fs::read_to_string(dir.join("serve.log")).unwrap_or_default();

    let restarted = serve(&dir, domain);
    let deadline = Instant::now() + Duration::from_secs(60);
    while !restarted.stderr_text().contains("was interrupted") {
        assert!(
            Instant::now() < deadline,
            "no interrupted mission reported:\n{}\nbefore the kill:\n{before}",
            restarted.stderr_text()
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    let map = SemanticMap::open_in(dir.join("data")).unwrap();
    map.integrity_check().unwrap();
    let record = map
        .latest_mission()
        .unwrap()
        .expect("the killed goal's record");
    assert_eq!(record.outcome, "interrupted");
    assert_eq!(record.tree, "keep_moving");
    assert!(
        record.report["ticks"].as_u64() > Some(0),
        "its last progress: {}",
        record.report
    );
    drop(map);

    let done = call(domain, goal("cycles: 2\n"), options(60.0)).unwrap_or_else(|e| {
        panic!("{e}\n{}", restarted.stderr_text());
    });
    assert!(done.result.success, "{:?}", done.result);
    let map = SemanticMap::open_in(dir.join("data")).unwrap();
    assert_eq!(
        map.latest_mission().unwrap().map(|m| m.outcome),
        Some("success".into())
    );
    assert_eq!(
        map.mission(&record.id).unwrap().map(|m| m.outcome),
        Some("interrupted".into())
    );
}

/// A running `jamb serve --mqtt URL`, killed (SIGKILL) when dropped. Its log goes to
/// `log`, for the failure messages.
struct MqttServe(Child);

impl MqttServe {
    fn start(config: &Path, url: &str, log: &Path) -> MqttServe {
        let log = std::fs::File::create(log).unwrap();
        let child = Command::new(env!("CARGO_BIN_EXE_jamb"))
            .args(["serve", "--mqtt", url, "--config"])
            .arg(config)
            .env_remove("JAMB_DATA_DIR")
            .env_remove("JAMB_CONFIG")
            .env_remove("JAMB_MQTT_PASSWORD")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .expect("jamb serve starts");
        MqttServe(child)
    }
}

impl Drop for MqttServe {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Over MQTT: a mission started from Home Assistant, its server killed with SIGKILL while
/// it runs, is published `interrupted` (same id) by the restarted server on the retained
/// mission topic, which the broker kept saying `running`; the map holds it interrupted.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_mission_started_over_mqtt_and_killed_is_published_interrupted_after_a_restart() {
    use super::mqtt_support::{mosquitto, Broker, Watcher};

    let Some(binary) = mosquitto() else {
        eprintln!("skipped: mosquitto is not installed (apt-get install mosquitto)");
        return;
    };
    let dir = scratch("mqtt");
    let config = config_in(&dir);
    let broker = Broker::start(binary, &dir);
    let log = |n: &str| std::fs::read_to_string(dir.join(n)).unwrap_or_default();

    let mut ha = Watcher::connect(broker.port, "home-assistant").await;
    let server = MqttServe::start(&config, &broker.url(), &dir.join("first.log"));
    // Announced (after subscribing to the commands): nothing has run yet.
    ha.wait_for("jamb/mission", 60, |v, _| v["state"] == "idle")
        .await;
    ha.send("jamb/start", br#"{"tree": "keep_moving"}"#).await;
    let accepted = ha
        .wait_for("jamb/response", 10, |v, _| v["command"] == "start")
        .await;
    assert_eq!(
        accepted["accepted"],
        true,
        "{accepted}\n{}",
        log("first.log")
    );
    let id = accepted["id"].as_str().unwrap().to_string();
    ha.wait_for("jamb/mission", 10, |v, _| {
        v["state"] == "running" && v["id"] == id.as_str()
    })
    .await;
    // Recorded as running when accepted, then refreshed with its progress.
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        let record = SemanticMap::open_in(dir.join("data"))
            .unwrap()
            .mission(&id)
            .unwrap();
        let record = record.unwrap_or_else(|| panic!("mission {id} not recorded"));
        assert_eq!(record.outcome, "running");
        assert_eq!(record.tree, "keep_moving");
        if record.report["ticks"].as_u64() > Some(0) {
            break;
        }
        assert!(
            Instant::now() < deadline,
            "never refreshed: {}",
            record.report
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    // Dropping the server kills it with SIGKILL.
    drop(server);

    let mut fresh = Watcher::connect(broker.port, "home-assistant-2").await;
    let _server = MqttServe::start(&config, &broker.url(), &dir.join("second.log"));
    let interrupted = fresh
        .wait_for("jamb/mission", 60, |v, _| v["state"] != "running")
        .await;
    assert_eq!(interrupted["state"], "interrupted", "{interrupted}");
    assert_eq!(interrupted["id"], id.as_str());
    assert_eq!(interrupted["tree"], "keep_moving");
    assert!(
        interrupted["failure_message"]
            .as_str()
            .is_some_and(|m| m.contains("stopped while the mission ran")),
        "{interrupted}"
    );
    let map = SemanticMap::open_in(dir.join("data")).unwrap();
    map.integrity_check().unwrap();
    let record = map
        .mission(&id)
        .unwrap()
        .expect("the killed mission's record");
    assert_eq!(record.outcome, "interrupted");
    assert!(
        record.report["ticks"].as_u64() > Some(0),
        "{}",
        record.report
    );
    assert!(
        log("second.log").contains("was interrupted"),
        "{}",
        log("second.log")
    );
    drop(map);
    drop(_server);
    let _ = std::fs::remove_dir_all(&dir);
}

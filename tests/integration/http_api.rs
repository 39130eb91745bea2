//! The HTTP mission API on loopback with a real client: every route, authentication, bad
//! input refused before anything moves, one mission at a time (409, opt-in preemption),
//! cancelling mid-mission stops the arm, the trace as server-sent events, and a finished
//! report read back by a new server over the same data directory.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use futures::StreamExt;
use jamb::backends::sim::SimBackend;
use jamb::frontends::http::{HttpServer, Settings, Token};
use jamb::mission::Executive;
use reqwest::StatusCode;
use serde_json::{json, Value};

const TOKEN: &str = "kitchen-s3cret";

fn tempdir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-http-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn executive(dir: &Path) -> (Arc<Executive>, SimBackend) {
    crate::sim_support::front_end_executive(dir)
}

fn settings(token: Option<&str>, allow_preempt: bool) -> Settings {
    Settings {
        bind: SocketAddr::from(([127, 0, 0, 1], 0)),
        token: token.and_then(Token::new),
        allow_preempt,
        body_limit_bytes: 4096,
    }
}

struct Api {
    base: String,
    client: reqwest::Client,
    token: Option<&'static str>,
}

impl Api {
    fn new(server: &HttpServer, token: Option<&'static str>) -> Self {
        Api {
            base: format!("http://{}", server.addr()),
            client: reqwest::Client::builder()
                .timeout(Duration::from_secs(60))
                .build()
                .unwrap(),
            token,
        }
    }

    fn request(&self, method: reqwest::Method, path: &str) -> reqwest::RequestBuilder {
        let r = self.client.request(method, format!("{}{path}", self.base));
        match self.token {
            Some(t) => r.bearer_auth(t),
            None => r,
        }
    }

    async fn get(&self, path: &str) -> (StatusCode, Value) {
        let response = self
            .request(reqwest::Method::GET, path)
            .send()
            .await
            .unwrap();
        let status = response.status();
        (status, response.json().await.unwrap_or(Value::Null))
    }

    async fn post(&self, path: &str, body: &Value) -> (StatusCode, Value) {
        let response = self
            .request(reqwest::Method::POST, path)
            .json(body)
            .send()
            .await
            .unwrap();
        let status = response.status();
        (status, response.json().await.unwrap_or(Value::Null))
    }

    async fn post_raw(&self, path: &str, body: impl Into<reqwest::Body>) -> (StatusCode, Value) {
        let response = self
            .request(reqwest::Method::POST, path)
            .header("content-type", "application/json")
            .body(body)
            .send()
            .await
            .unwrap();
        let status = response.status();
        (status, response.json().await.unwrap_or(Value::Null))
    }

    /// Polls a mission until it is no longer running.
    async fn wait_done(&self, id: &str) -> Value {
        for _ in 0..1200 {
            let (status, view) = self.get(&format!("/v1/missions/{id}")).await;
            assert_eq!(status, StatusCode::OK, "{view}");
            if view["status"] != "running" {
                return view;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        panic!("mission {id} still running after 60 s");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_route_needs_the_token_but_healthz_and_the_document_matches_the_router() {
    let dir = tempdir("routes");
    let (exec, _sim) = executive(&dir);
    // Another address than loopback without a token is refused.
    let mut open = settings(None, false);
    open.bind = SocketAddr::from(([0, 0, 0, 0], 0));
    assert!(HttpServer::start(exec.clone(), open).await.is_err());

    let server = HttpServer::start(exec.clone(), settings(Some(TOKEN), false))
        .await
        .unwrap();
    let anonymous = Api::new(&server, None);
    let wrong = Api::new(&server, Some("kitchen-s3cres"));
    let api = Api::new(&server, Some(TOKEN));

    assert_eq!(anonymous.get("/healthz").await.0, StatusCode::OK);
    let (status, document) = api.get("/openapi.json").await;
    assert_eq!(status, StatusCode::OK);
    assert!(document["openapi"].as_str().unwrap().starts_with("3."));
    let operations = jamb::frontends::http::openapi::operations(&document);
    let mut routes: Vec<(String, String)> = jamb::frontends::http::routes::routes()
        .iter()
        .map(|r| (r.method.to_string(), r.path.to_string()))
        .collect();
    routes.sort();
    assert_eq!(operations, routes, "the document and the router disagree");
    for (method, path) in &operations {
        let concrete = path.replace("{id}", "no-such-mission");
        let method: reqwest::Method = method.parse().unwrap();
        for client in [&anonymous, &wrong, &api] {
            let response = client
                .request(method.clone(), &concrete)
                .send()
                .await
                .unwrap();
            let status = response.status();
            assert_ne!(status, StatusCode::METHOD_NOT_ALLOWED, "{method} {path}");
            let public = path == "/healthz";
            if client.token == Some(TOKEN) || public {
                assert_ne!(status, StatusCode::UNAUTHORIZED, "{method} {path}");
                let body: Value = response.json().await.unwrap_or(Value::Null);
                assert_ne!(
                    body["error"], "no such route",
                    "{method} {path} is not routed"
                );
            } else {
                assert_eq!(status, StatusCode::UNAUTHORIZED, "{method} {path}");
                assert_eq!(
                    response
                        .headers()
                        .get("www-authenticate")
                        .map(|v| v.as_bytes()),
                    Some(&b"Bearer"[..])
                );
            }
        }
    }
    let (status, body) = api.get("/no/such/route").await;
    assert_eq!(status, StatusCode::NOT_FOUND, "{body}");

    let (status, trees) = api.get("/v1/trees").await;
    assert_eq!(status, StatusCode::OK);
    let trees = trees["trees"].as_array().unwrap();
    let names: Vec<&str> = trees.iter().map(|t| t["name"].as_str().unwrap()).collect();
    for name in ["open_door", "open_fridge", "keep_moving"] {
        assert!(names.contains(&name), "{names:?}");
    }
    let open_door = trees.iter().find(|t| t["name"] == "open_door").unwrap();
    assert_eq!(open_door["main"], "OpenDoor");
    let target = open_door["ports"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "target")
        .expect("open_door declares a target port");
    assert_eq!(target["type"], "float");
    assert_eq!(target["default"], json!(1.4));

    let (status, doors) = api.get("/v1/doors").await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(doors["doors"], json!([]));
    let response = api
        .request(reqwest::Method::GET, "/metrics")
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    let text = response.text().await.unwrap();
    assert!(text.contains("jamb_missions_running 0"), "{text}");
    assert!(text.ends_with("# EOF\n"), "{text}");

    // A token file works like the token itself.
    let token_file = dir.join("token");
    std::fs::write(&token_file, format!("{TOKEN}\n")).unwrap();
    let config = jamb::mission::HttpConfig {
        token_file: Some(token_file),
        ..Default::default()
    };
    let from_file = Settings::from_config(&config).unwrap();
    assert!(from_file.token.unwrap().matches(TOKEN.as_bytes()));
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_requests_are_refused_with_a_message_before_anything_moves() {
    let dir = tempdir("bad");
    let (exec, sim) = executive(&dir);
    let server = HttpServer::start(exec.clone(), settings(Some(TOKEN), false))
        .await
        .unwrap();
    let api = Api::new(&server, Some(TOKEN));

    let (status, body) = api.post_raw("/v1/missions", "{\"tree\": ").await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(
        body["error"].as_str().unwrap().contains("malformed JSON"),
        "{body}"
    );
    let (status, body) = api
        .post("/v1/missions", &json!({ "tree": "open_door", "speed": 3 }))
        .await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{body}");
    assert!(body["error"].as_str().unwrap().contains("speed"), "{body}");
    let (status, body) = api.post("/v1/missions", &json!([1, 2])).await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{body}");

    let huge = json!({ "tree": "open_door", "params": { "door_class": "x".repeat(10_000) } });
    let (status, _) = api.post("/v1/missions", &huge).await;
    assert_eq!(status, StatusCode::PAYLOAD_TOO_LARGE);

    let (status, body) = api
        .post("/v1/missions", &json!({ "tree": "no_such_tree" }))
        .await;
    assert_eq!(status, StatusCode::NOT_FOUND, "{body}");
    for name in [
        "../../etc/passwd",
        "/etc/passwd",
        "open_door.yaml",
        "..",
        "",
    ] {
        let (status, body) = api.post("/v1/missions", &json!({ "tree": name })).await;
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{name}: {body}");
        assert!(
            body["error"].as_str().unwrap().contains("plain name"),
            "{body}"
        );
    }
    let (status, body) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "open_door", "params": { "target": "wide" } }),
        )
        .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_eq!(body["port"], "target");
    assert!(body["error"].as_str().unwrap().contains("number"), "{body}");
    let (status, body) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "open_door", "params": { "speed": 1 } }),
        )
        .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert_eq!(body["port"], "speed");
    let (status, body) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "open_door", "main": "NoSuchTree" }),
        )
        .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");

    let (status, _) = api.get("/v1/missions/latest").await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    let (status, _) = api.post("/v1/missions/nope/cancel", &json!({})).await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    assert_eq!(sim.ground_truth().time(), 0.0, "nothing moved");
    server.shutdown().await;
}

/// Reads server-sent events until `end`; returns (trace events, end data).
async fn read_events(api: &Api, id: &str) -> (Vec<Value>, Value) {
    let response = api
        .request(reqwest::Method::GET, &format!("/v1/missions/{id}/events"))
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    assert!(response.headers()["content-type"]
        .to_str()
        .unwrap()
        .starts_with("text/event-stream"));
    let mut stream = response.bytes_stream();
    let mut text = String::new();
    let mut traces = Vec::new();
    loop {
        while let Some(at) = text.find("\n\n") {
            let block: String = text.drain(..at + 2).collect();
            let mut event = "message";
            let mut data = String::new();
            for line in block.lines() {
                if let Some(e) = line.strip_prefix("event: ") {
                    event = if e == "trace" { "trace" } else { "end" };
                    if e != "trace" && e != "end" {
                        panic!("unexpected event {e}");
                    }
                } else if let Some(d) = line.strip_prefix("data: ") {
                    data.push_str(d);
                }
            }
            if data.is_empty() {
                continue;
            }
            let value: Value = serde_json::from_str(&data).unwrap();
            if event == "end" {
                return (traces, value);
            }
            traces.push(value);
        }
        let chunk = tokio::time::timeout(Duration::from_secs(60), stream.next())
            .await
            .expect("events keep coming")
            .expect("the stream ends only after `end`")
            .unwrap();
        text.push_str(&String::from_utf8_lossy(&chunk));
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_mission_streams_its_trace_and_its_report_outlives_the_server() {
    let dir = tempdir("report");
    let (exec, _sim) = executive(&dir);
    let server = HttpServer::start(exec.clone(), settings(None, false))
        .await
        .unwrap();
    let api = Api::new(&server, None);
    let (status, started) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "open_door", "params": { "door_class": "door" } }),
        )
        .await;
    assert_eq!(status, StatusCode::ACCEPTED, "{started}");
    assert_eq!(started["status"], "running");
    let id = started["id"].as_str().unwrap().to_string();

    let (traces, end) = read_events(&api, &id).await;
    assert_eq!(end["status"], "success", "{end}");
    assert!(traces.len() > 10, "{} trace events", traces.len());
    assert!(traces
        .iter()
        .any(|t| t["kind"] == "Unlatch" && t["to"] == "success"));
    // A subscriber after the end gets the whole trace again, then the end.
    let (again, end) = read_events(&api, &id).await;
    assert_eq!(again, traces);
    assert_eq!(end["status"], "success");

    let view = api.wait_done(&id).await;
    assert_eq!(view["status"], "success", "{view}");
    assert_eq!(view["report"]["outcome"], "success");
    assert_eq!(view["report"]["tree"], "OpenDoor");
    assert!(view["ticks"].as_u64().unwrap() > 0);
    let (_, latest) = api.get("/v1/missions/latest").await;
    assert_eq!(latest["id"], view["id"]);
    let (_, doors) = api.get("/v1/doors").await;
    assert_eq!(doors["doors"].as_array().unwrap().len(), 1, "{doors}");
    let metrics = api
        .request(reqwest::Method::GET, "/metrics")
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(
        metrics.contains("jamb_missions_total{outcome=\"success\"} 1"),
        "{metrics}"
    );
    assert!(
        metrics.contains("jamb_skill_duration_seconds_count{skill=\"Unlatch\"} 1"),
        "{metrics}"
    );
    server.shutdown().await;
    drop(exec);

    // A new robot session over the same data directory still knows the mission.
    let restarted = HttpServer::start(executive(&dir).0, settings(None, false))
        .await
        .unwrap();
    let api = Api::new(&restarted, None);
    let (status, stored) = api.get(&format!("/v1/missions/{id}")).await;
    assert_eq!(status, StatusCode::OK, "{stored}");
    assert_eq!(stored["status"], "success");
    assert_eq!(stored["report"], view["report"]);
    let (_, latest) = api.get("/v1/missions/latest").await;
    assert_eq!(latest["id"], json!(id));
    let (_, end) = read_events(&api, &id).await;
    assert_eq!(end["status"], "success");
    let (status, _) = api
        .post(&format!("/v1/missions/{id}/cancel"), &json!({}))
        .await;
    assert_eq!(status, StatusCode::CONFLICT);
    restarted.shutdown().await;
}

/// The simulated time and hand pose now.
fn robot_now(sim: &SimBackend) -> (f64, nalgebra::Vector3<f64>) {
    let truth = sim.ground_truth();
    (truth.time(), truth.commanded_hand_pose().translation.vector)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_mission_at_a_time_cancel_stops_the_arm_and_preempting_is_opt_in() {
    let dir = tempdir("cancel");
    let (exec, sim) = executive(&dir);
    let server = HttpServer::start(exec.clone(), settings(None, false))
        .await
        .unwrap();
    let api = Api::new(&server, None);
    let (status, started) = api
        .post("/v1/missions", &json!({ "tree": "keep_moving" }))
        .await;
    assert_eq!(status, StatusCode::ACCEPTED, "{started}");
    let id = started["id"].as_str().unwrap().to_string();

    let (status, body) = api
        .post("/v1/missions", &json!({ "tree": "open_door" }))
        .await;
    assert_eq!(status, StatusCode::CONFLICT, "{body}");
    assert!(body["error"].as_str().unwrap().contains(&id), "{body}");
    let (status, body) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "open_door", "preempt": true }),
        )
        .await;
    assert_eq!(status, StatusCode::CONFLICT, "{body}");
    assert!(
        body["error"].as_str().unwrap().contains("allow_preempt"),
        "{body}"
    );

    // The robot is moving.
    let mut samples = Vec::new();
    for _ in 0..100 {
        samples.push(robot_now(&sim));
        let (t0, p0) = samples[0];
        let (t1, p1) = *samples.last().unwrap();
        if t1 > t0 + 1.0 && (p1 - p0).norm() > 1e-3 {
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let (t0, p0) = samples[0];
    let (t1, p1) = *samples.last().unwrap();
    assert!(t1 > t0 && (p1 - p0).norm() > 1e-3, "the hand did not move");
    let (_, view) = api.get(&format!("/v1/missions/{id}")).await;
    assert_eq!(view["status"], "running");
    assert!(!view["active_path"].as_str().unwrap().is_empty(), "{view}");

    let (status, cancelled) = api
        .post(&format!("/v1/missions/{id}/cancel"), &json!({}))
        .await;
    assert_eq!(status, StatusCode::OK, "{cancelled}");
    assert_eq!(cancelled["status"], "cancelled");
    assert_eq!(cancelled["report"]["outcome"], "cancelled");
    // Nothing moves any more: a simulated second later the commanded hand is where it was.
    let (_, before) = robot_now(&sim);
    exec.services().robot.clock.sleep(1.0).await.unwrap();
    let (_, after) = robot_now(&sim);
    assert!(
        (after - before).norm() < 1e-6,
        "the hand keeps moving after the cancel"
    );
    let (status, _) = api
        .post(&format!("/v1/missions/{id}/cancel"), &json!({}))
        .await;
    assert_eq!(status, StatusCode::CONFLICT);
    server.shutdown().await;

    // Where the configuration allows it, a preempting request cancels the running mission.
    let server = HttpServer::start(exec.clone(), settings(None, true))
        .await
        .unwrap();
    let api = Api::new(&server, None);
    let (_, first) = api
        .post("/v1/missions", &json!({ "tree": "keep_moving" }))
        .await;
    let first = first["id"].as_str().unwrap().to_string();
    let (status, body) = api
        .post("/v1/missions", &json!({ "tree": "keep_moving" }))
        .await;
    assert_eq!(status, StatusCode::CONFLICT, "{body}");
    let (status, second) = api
        .post(
            "/v1/missions",
            &json!({ "tree": "keep_moving", "preempt": true, "params": { "cycles": 100000 } }),
        )
        .await;
    assert_eq!(status, StatusCode::ACCEPTED, "{second}");
    let (_, first_view) = api.get(&format!("/v1/missions/{first}")).await;
    assert_eq!(first_view["status"], "cancelled", "{first_view}");
    let second = second["id"].as_str().unwrap().to_string();
    let (_, second_view) = api.get(&format!("/v1/missions/{second}")).await;
    assert_eq!(second_view["status"], "running");
    let (status, _) = api
        .post(&format!("/v1/missions/{second}/cancel"), &json!({}))
        .await;
    assert_eq!(status, StatusCode::OK);
    let metrics = api
        .request(reqwest::Method::GET, "/metrics")
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(
        metrics.contains("jamb_missions_total{outcome=\"cancelled\"} 2"),
        "{metrics}"
    );
    server.shutdown().await;
}

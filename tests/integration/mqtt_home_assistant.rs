//! Home Assistant over MQTT against a real mosquitto started by the test: discovery and
//! availability on connect, a door opened from a start command with progress and report,
//! malformed and refused commands (nothing starts), a start while a mission runs, cancel,
//! a broker restart (jamb reconnects and republishes discovery), and the last will.
//! Skips with a message when mosquitto is not installed (`apt-get install mosquitto`).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::time::Duration;

use jamb::frontends::mqtt::{MqttBridge, MqttSettings};
use jamb::mission::{Executive, MqttConfig};
use serde_json::Value;

use super::mqtt_support::{free_port, mosquitto, Broker, Watcher};

fn tempdir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-mqtt-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn executive(dir: &Path) -> Arc<Executive> {
    crate::sim_support::front_end_executive(dir).0
}

fn settings(url: &str) -> MqttSettings {
    settings_with(url, MqttConfig::default())
}

fn settings_with(url: &str, config: MqttConfig) -> MqttSettings {
    let config = MqttConfig {
        progress_hz: 20.0,
        ..config
    };
    MqttSettings::from_config(&config, Some(url)).unwrap()
}

/// Runs a tool of the test's, failing the test with its output when it fails.
fn run_tool(program: &str, args: &[&str], dir: &Path) {
    let output = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{program}: {e}"));
    assert!(
        output.status.success(),
        "{program} {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn tool_exists(program: &str) -> bool {
    Command::new(program)
        .arg("--help")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

fn refused_with(says: &'static str) -> impl Fn(&Value, &str) -> bool {
    move |v, _| v["accepted"] == false && v["error"].as_str().is_some_and(|e| e.contains(says))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn home_assistant_drives_missions_over_a_real_broker() {
    let Some(binary) = mosquitto() else {
        eprintln!("skipped: mosquitto is not installed (apt-get install mosquitto)");
        return;
    };
    let dir = tempdir("cycle");
    let mut broker = Broker::start(binary, &dir);
    let mut ha = Watcher::connect(broker.port, "home-assistant").await;
    let bridge = MqttBridge::start(executive(&dir), settings(&broker.url())).await;

    // Discovery: a button per tree, the mission sensor, the cancel button; online.
    let button = ha
        .wait_for(
            "homeassistant/button/jamb_hsr/open_fridge/config",
            30,
            |_, _| true,
        )
        .await;
    assert_eq!(button["name"], "Open fridge");
    assert_eq!(button["command_topic"], "jamb/start");
    assert_eq!(button["availability_topic"], "jamb/availability");
    ha.wait_for(
        "homeassistant/sensor/jamb_hsr/mission/config",
        10,
        |v, _| v["state_topic"] == "jamb/mission",
    )
    .await;
    ha.wait_for("jamb/availability", 10, |_, t| t == "online")
        .await;
    ha.wait_for("jamb/mission", 10, |v, _| v["state"] == "idle")
        .await;

    // Malformed and refused commands start nothing.
    for (payload, says) in [
        (&b"open the door"[..], "malformed"),
        (br#"{"tree": "open_door", "speed": 3}"#, "malformed"),
        (br#"{"tree": "../trees/open_door"}"#, "plain name"),
        (br#"{"tree": "open_garage"}"#, "no tree 'open_garage'"),
    ] {
        ha.send("jamb/start", payload).await;
        ha.wait_for("jamb/response", 10, refused_with(says)).await;
    }
    ha.send(
        "jamb/start",
        br#"{"tree": "open_door", "params": {"target": "wide"}}"#,
    )
    .await;
    let bad_param = ha
        .wait_for("jamb/response", 10, |v, _| v["accepted"] == false)
        .await;
    assert_eq!(bad_param["port"], "target", "{bad_param}");
    ha.send("jamb/cancel", b"cancel").await;
    ha.wait_for("jamb/response", 10, refused_with("no mission is running"))
        .await;
    let started_before = ha
        .seen
        .iter()
        .any(|(t, p, _)| t == "jamb/mission" && String::from_utf8_lossy(p).contains("running"));
    assert!(!started_before, "a refused command started a mission");

    // A door opened from the button's payload: accepted, progress, then the report.
    ha.send("jamb/start", br#"{"tree":"open_door"}"#).await;
    let accepted = ha
        .wait_for("jamb/response", 10, |v, _| v["accepted"] == true)
        .await;
    let id = accepted["id"].as_str().unwrap().to_string();
    // A second start while it runs is refused: the robot does one mission at a time.
    ha.send("jamb/start", br#"{"tree":"open_fridge"}"#).await;
    ha.wait_for("jamb/response", 10, refused_with("running"))
        .await;
    let running = ha
        .wait_for("jamb/mission", 30, |v, _| {
            v["state"] == "running" && v["active_node"].is_string()
        })
        .await;
    assert_eq!(running["id"], id.as_str());
    // The report comes first, then the sensor's final state.
    let report = ha.wait_for("jamb/report", 180, |_, _| true).await;
    assert_eq!(report["outcome"], "success", "{report}");
    assert_eq!(report["tree"], "OpenDoor");
    let done = ha
        .wait_for("jamb/mission", 10, |v, _| v["state"] != "running")
        .await;
    assert_eq!(done["state"], "succeeded", "{done}");
    assert_eq!(done["id"], id.as_str());

    // Cancel from the cancel button's payload.
    ha.send("jamb/start", br#"{"tree":"keep_moving"}"#).await;
    ha.wait_for("jamb/response", 10, |v, _| v["accepted"] == true)
        .await;
    ha.wait_for("jamb/mission", 30, |v, _| v["state"] == "running")
        .await;
    ha.send("jamb/cancel", b"cancel").await;
    ha.wait_for("jamb/response", 10, |v, _| {
        v["command"] == "cancel" && v["accepted"] == true
    })
    .await;
    ha.wait_for("jamb/mission", 30, |v, _| v["state"] == "cancelled")
        .await;

    // The broker restarts and forgets everything; jamb reconnects and republishes.
    broker.restart();
    let mut fresh = Watcher::connect(broker.port, "home-assistant-2").await;
    fresh
        .wait_for(
            "homeassistant/button/jamb_hsr/open_door/config",
            60,
            |_, _| true,
        )
        .await;
    fresh
        .wait_for("jamb/availability", 10, |_, t| t == "online")
        .await;
    fresh
        .wait_for("jamb/mission", 10, |v, _| v["state"] == "cancelled")
        .await;

    // Stopping marks the robot unavailable.
    bridge.shutdown().await;
    fresh
        .wait_for("jamb/availability", 10, |_, t| t == "offline")
        .await;
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_jamb_is_marked_offline_by_its_last_will() {
    let Some(binary) = mosquitto() else {
        eprintln!("skipped: mosquitto is not installed (apt-get install mosquitto)");
        return;
    };
    let dir = tempdir("will");
    let broker = Broker::start(binary, &dir);
    let mut ha = Watcher::connect(broker.port, "home-assistant").await;
    let mut jamb = Command::new(env!("CARGO_BIN_EXE_jamb"))
        .current_dir(&dir)
        .env("JAMB_DATA_DIR", dir.join("data"))
        .env_remove("JAMB_CONFIG")
        .args(["serve", "--mqtt", &broker.url()])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Discovery comes before availability.
    ha.wait_for(
        "homeassistant/button/jamb_hsr/go_through/config",
        60,
        |_, _| true,
    )
    .await;
    ha.wait_for("jamb/availability", 10, |_, t| t == "online")
        .await;
    jamb.kill().unwrap();
    let _ = jamb.wait();
    // The broker notices the dropped connection within 1.5 keep-alives (10 s).
    ha.wait_for("jamb/availability", 30, |_, t| t == "offline")
        .await;
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_broker_with_passwords_admits_jamb_with_its_own_and_not_with_a_wrong_one() {
    let Some(binary) = mosquitto() else {
        eprintln!("skipped: mosquitto is not installed (apt-get install mosquitto)");
        return;
    };
    if !tool_exists("mosquitto_passwd") {
        eprintln!("skipped: mosquitto_passwd is not installed");
        return;
    }
    let dir = tempdir("password");
    run_tool(
        "mosquitto_passwd",
        &["-c", "-b", "passwords", "jamb", "door-s3cret"],
        &dir,
    );
    run_tool(
        "mosquitto_passwd",
        &["-b", "passwords", "ha", "ha-s3cret"],
        &dir,
    );
    let broker = Broker::with_config(
        binary,
        &dir,
        &format!(
            "allow_anonymous false\npassword_file {}\n",
            dir.join("passwords").display()
        ),
    );
    let mut ha =
        Watcher::connect_as(broker.port, "home-assistant", Some(("ha", "ha-s3cret"))).await;
    std::fs::write(dir.join("wrong"), "guess\n").unwrap();
    let wrong = MqttBridge::start(
        executive(&dir),
        settings_with(
            &broker.url(),
            MqttConfig {
                username: Some("jamb".into()),
                password_file: Some(dir.join("wrong")),
                ..MqttConfig::default()
            },
        ),
    )
    .await;
    tokio::time::sleep(Duration::from_secs(2)).await;
    wrong.shutdown().await;
    while let Ok((topic, payload, _)) = ha.messages.try_recv() {
        assert!(
            topic != "jamb/availability" || payload != b"online",
            "a wrong password got in"
        );
    }
    std::fs::write(dir.join("right"), "door-s3cret\n").unwrap();
    let bridge = MqttBridge::start(
        executive(&dir),
        settings_with(
            &broker.url(),
            MqttConfig {
                username: Some("jamb".into()),
                password_file: Some(dir.join("right")),
                ..MqttConfig::default()
            },
        ),
    )
    .await;
    ha.wait_for("jamb/availability", 30, |_, t| t == "online")
        .await;
    bridge.shutdown().await;
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn jamb_connects_over_tls_to_a_broker_it_trusts_and_not_to_one_it_does_not() {
    let Some(binary) = mosquitto() else {
        eprintln!("skipped: mosquitto is not installed (apt-get install mosquitto)");
        return;
    };
    if !tool_exists("openssl") {
        eprintln!("skipped: openssl is not installed");
        return;
    }
    let dir = tempdir("tls");
    // A CA, a server certificate for 127.0.0.1 signed by it, and a CA nobody signed with.
    let tools: [&[&str]; 4] = [
        &[
            "req",
            "-x509",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-keyout",
            "ca.key",
            "-out",
            "ca.pem",
            "-days",
            "2",
            "-subj",
            "/CN=jamb test CA",
        ],
        &[
            "req",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-keyout",
            "server.key",
            "-out",
            "server.csr",
            "-subj",
            "/CN=127.0.0.1",
        ],
        &[
            "x509",
            "-req",
            "-in",
            "server.csr",
            "-CA",
            "ca.pem",
            "-CAkey",
            "ca.key",
            "-CAcreateserial",
            "-out",
            "server.pem",
            "-days",
            "2",
            "-extfile",
            "san.cnf",
        ],
        &[
            "req",
            "-x509",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-keyout",
            "other.key",
            "-out",
            "other.pem",
            "-days",
            "2",
            "-subj",
            "/CN=someone else",
        ],
    ];
    std::fs::write(dir.join("san.cnf"), "subjectAltName=IP:127.0.0.1\n").unwrap();
    for args in tools {
        run_tool("openssl", args, &dir);
    }
    // A broker started as root reads its key as the user it drops to.
    {
        use std::os::unix::fs::PermissionsExt;
        let key = dir.join("server.key");
        std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o644)).unwrap();
    }
    let tls_port = free_port();
    let broker = Broker::with_config(
        binary,
        &dir,
        &format!(
            "allow_anonymous true\nlistener {tls_port} 127.0.0.1\ncafile {}\ncertfile {}\nkeyfile {}\n",
            dir.join("ca.pem").display(),
            dir.join("server.pem").display(),
            dir.join("server.key").display()
        ),
    );
    let url = format!("mqtts://127.0.0.1:{tls_port}");
    let mut ha = Watcher::connect(broker.port, "home-assistant").await;
    let untrusting = MqttBridge::start(
        executive(&dir),
        settings_with(
            &url,
            MqttConfig {
                ca_file: Some(dir.join("other.pem")),
                ..MqttConfig::default()
            },
        ),
    )
    .await;
    tokio::time::sleep(Duration::from_secs(2)).await;
    untrusting.shutdown().await;
    while let Ok((topic, payload, _)) = ha.messages.try_recv() {
        assert!(
            topic != "jamb/availability" || payload != b"online",
            "jamb trusted a broker its CA did not sign"
        );
    }
    let bridge = MqttBridge::start(
        executive(&dir),
        settings_with(
            &url,
            MqttConfig {
                ca_file: Some(dir.join("ca.pem")),
                ..MqttConfig::default()
            },
        ),
    )
    .await;
    ha.wait_for("jamb/availability", 30, |_, t| t == "online")
        .await;
    ha.wait_for("jamb/mission", 10, |v, _| v["state"] == "idle")
        .await;
    bridge.shutdown().await;
    let _ = std::fs::remove_dir_all(&dir);
}

//! A real mosquitto for the MQTT tests (started by the test, on loopback, forgetting
//! everything when stopped) and a Home Assistant stand-in that records what it receives.

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use rumqttc::{AsyncClient, Event, MqttOptions, Packet, QoS};
use serde_json::Value;
use tokio::sync::mpsc;

/// The installed mosquitto, if any (the tests skip without it).
pub fn mosquitto() -> Option<PathBuf> {
    [
        "/usr/sbin/mosquitto",
        "/usr/bin/mosquitto",
        "/usr/local/sbin/mosquitto",
    ]
    .iter()
    .map(PathBuf::from)
    .find(|p| p.is_file())
}

/// A loopback port nobody listens on now.
pub fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// A mosquitto on loopback that forgets everything when stopped (no persistence), so a
/// restart shows whether jamb republishes.
pub struct Broker {
    binary: PathBuf,
    config: PathBuf,
    pub port: u16,
    child: Option<Child>,
}

impl Broker {
    pub fn start(binary: PathBuf, dir: &Path) -> Broker {
        Self::with_config(binary, dir, "allow_anonymous true\n")
    }

    /// A broker with a plain listener on `port` and `extra` configuration after it.
    pub fn with_config(binary: PathBuf, dir: &Path, extra: &str) -> Broker {
        let port = free_port();
        let config = dir.join("mosquitto.conf");
        std::fs::write(
            &config,
            format!("per_listener_settings false\npersistence false\nlistener {port} 127.0.0.1\n{extra}"),
        )
        .unwrap();
        let mut broker = Broker {
            binary,
            config,
            port,
            child: None,
        };
        broker.restart();
        broker
    }

    pub fn restart(&mut self) {
        self.stop();
        let child = Command::new(&self.binary)
            .arg("-c")
            .arg(&self.config)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("mosquitto starts");
        self.child = Some(child);
        let deadline = Instant::now() + Duration::from_secs(10);
        while std::net::TcpStream::connect(("127.0.0.1", self.port)).is_err() {
            assert!(Instant::now() < deadline, "mosquitto did not listen");
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    pub fn stop(&mut self) {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }

    pub fn url(&self) -> String {
        format!("mqtt://127.0.0.1:{}", self.port)
    }
}

impl Drop for Broker {
    fn drop(&mut self) {
        self.stop();
    }
}

/// A Home Assistant stand-in: subscribed to everything, it records what arrives.
pub struct Watcher {
    client: AsyncClient,
    pub messages: mpsc::UnboundedReceiver<(String, Vec<u8>, bool)>,
    pub seen: Vec<(String, Vec<u8>, bool)>,
}

impl Watcher {
    pub async fn connect(port: u16, name: &str) -> Watcher {
        Self::connect_as(port, name, None).await
    }

    pub async fn connect_as(port: u16, name: &str, login: Option<(&str, &str)>) -> Watcher {
        let mut options = MqttOptions::new(name, "127.0.0.1", port);
        options.set_keep_alive(Duration::from_secs(5));
        if let Some((user, password)) = login {
            options.set_credentials(user, password);
        }
        let (client, mut events) = AsyncClient::new(options, 64);
        client.subscribe("#", QoS::AtLeastOnce).await.unwrap();
        let (tx, rx) = mpsc::unbounded_channel();
        tokio::spawn(async move {
            loop {
                match events.poll().await {
                    Ok(Event::Incoming(Packet::Publish(p))) => {
                        if tx.send((p.topic, p.payload.to_vec(), p.retain)).is_err() {
                            return;
                        }
                    }
                    Ok(_) => {}
                    Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
                }
            }
        });
        Watcher {
            client,
            messages: rx,
            seen: Vec::new(),
        }
    }

    /// Waits for a message on `topic` whose JSON (or text) `accept` takes; fails after
    /// `seconds`.
    pub async fn wait_for(
        &mut self,
        topic: &str,
        seconds: u64,
        accept: impl Fn(&Value, &str) -> bool,
    ) -> Value {
        let deadline = tokio::time::Instant::now() + Duration::from_secs(seconds);
        loop {
            let next = tokio::time::timeout_at(deadline, self.messages.recv()).await;
            let Ok(Some((t, payload, retain))) = next else {
                let topics: Vec<&str> = self.seen.iter().map(|(t, _, _)| t.as_str()).collect();
                panic!("no matching message on {topic} within {seconds} s; seen: {topics:?}");
            };
            self.seen.push((t.clone(), payload.clone(), retain));
            if t != topic {
                continue;
            }
            let text = String::from_utf8_lossy(&payload).into_owned();
            let json = serde_json::from_str(&text).unwrap_or(Value::Null);
            if accept(&json, &text) {
                return json;
            }
        }
    }

    pub async fn send(&self, topic: &str, payload: &[u8]) {
        self.client
            .publish(topic, QoS::AtLeastOnce, false, payload.to_vec())
            .await
            .unwrap();
    }
}

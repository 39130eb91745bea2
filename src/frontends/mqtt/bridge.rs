//! The link itself: one task polls the broker connection (rumqttc reconnects after every
//! error), republishes discovery, availability and the mission's state on each
//! connection, and turns start and cancel commands into missions of the executive.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use rumqttc::{AsyncClient, Event, EventLoop, Packet, QoS};
use tokio::sync::watch;
use tokio::task::JoinHandle;

use super::discovery::configurations;
use super::messages::{MissionMessage, Response, StartCommand};
use super::settings::MqttSettings;
use crate::mission::catalogue::{self, RequestError};
use crate::mission::{Executive, Mission, MissionReport, RunOptions};

/// How long a retry waits after the connection fails.
const RECONNECT_WAIT: Duration = Duration::from_secs(1);
/// How long a stop waits for the running mission to end.
const STOP_WAIT: Duration = Duration::from_secs(10);

/// A running bridge between the broker and the executive.
pub struct MqttBridge {
    shared: Arc<Shared>,
    stop: watch::Sender<bool>,
    task: JoinHandle<()>,
}

struct Shared {
    executive: Arc<Executive>,
    settings: MqttSettings,
    client: AsyncClient,
    /// The latest mission message: republished on every connection.
    last: Mutex<MissionMessage>,
    stopping: AtomicBool,
}

impl MqttBridge {
    /// Starts connecting (and reconnecting for as long as the bridge runs).
    pub fn start(executive: Arc<Executive>, settings: MqttSettings) -> MqttBridge {
        let (client, events) = AsyncClient::new(settings.options(), 64);
        let shared = Arc::new(Shared {
            executive,
            settings,
            client,
            last: Mutex::new(MissionMessage::idle()),
            stopping: AtomicBool::new(false),
        });
        let (stop, stopped) = watch::channel(false);
        let task = tokio::spawn(poll(shared.clone(), events, stopped));
        MqttBridge { shared, stop, task }
    }

    /// Cancels a running mission (waiting for it to end), marks the robot unavailable and
    /// disconnects.
    pub async fn shutdown(self) {
        self.shared.stopping.store(true, Ordering::SeqCst);
        if let Some(running) = self.shared.executive.running() {
            running.stop(STOP_WAIT).await;
        }
        let topics = &self.shared.settings.topics;
        let client = &self.shared.client;
        let _ = client
            .publish(topics.availability(), QoS::AtLeastOnce, true, "offline")
            .await;
        let _ = client.disconnect().await;
        let _ = tokio::time::timeout(Duration::from_secs(2), async {
            while !self.task.is_finished() {
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
        })
        .await;
        let _ = self.stop.send(true);
        let _ = self.task.await;
    }
}

async fn poll(shared: Arc<Shared>, mut events: EventLoop, mut stopped: watch::Receiver<bool>) {
    let (host, port) = (&shared.settings.host, shared.settings.port);
    let mut connected = false;
    let mut last_error = String::new();
    loop {
        let event = tokio::select! {
            _ = stopped.changed() => return,
            event = events.poll() => event,
        };
        match event {
            Ok(Event::Incoming(Packet::ConnAck(_))) => {
                connected = true;
                last_error.clear();
                eprintln!("mqtt: connected to {host}:{port}");
                tokio::spawn(announce(shared.clone()));
            }
            Ok(Event::Incoming(Packet::Publish(publish))) => {
                on_command(&shared, &publish.topic, publish.payload.to_vec());
            }
            Ok(Event::Outgoing(rumqttc::Outgoing::Disconnect)) => {
                if shared.stopping.load(Ordering::SeqCst) {
                    return;
                }
            }
            Ok(_) => {}
            Err(e) => {
                if shared.stopping.load(Ordering::SeqCst) {
                    return;
                }
                let text = e.to_string();
                if connected {
                    eprintln!("mqtt: connection to {host}:{port} lost ({text}); reconnecting");
                } else if text != last_error {
                    eprintln!("mqtt: cannot connect to {host}:{port} ({text}); retrying");
                }
                connected = false;
                last_error = text;
                tokio::select! {
                    _ = stopped.changed() => return,
                    _ = tokio::time::sleep(RECONNECT_WAIT) => {}
                }
            }
        }
    }
}

/// On each connection: subscribe to the commands, then publish discovery, availability
/// and the mission's state, all retained (a restarted broker forgets them).
async fn announce(shared: Arc<Shared>) {
    let topics = &shared.settings.topics;
    let client = &shared.client;
    for topic in [topics.start(), topics.cancel()] {
        if let Err(e) = client.subscribe(topic.clone(), QoS::AtLeastOnce).await {
            eprintln!("mqtt: cannot subscribe to {topic}: {e}");
        }
    }
    let executive = shared.executive.clone();
    let trees = tokio::task::spawn_blocking(move || catalogue::list(&executive))
        .await
        .unwrap_or_default();
    for config in configurations(topics, &shared.settings.device_name, &trees) {
        let _ = client
            .publish(
                config.topic,
                QoS::AtLeastOnce,
                true,
                config.payload.to_string(),
            )
            .await;
    }
    let _ = client
        .publish(topics.availability(), QoS::AtLeastOnce, true, "online")
        .await;
    let last = shared.last.lock().map(|m| m.clone()).ok();
    if let Some(message) = last {
        publish_mission(&shared, &message).await;
    }
}

fn on_command(shared: &Arc<Shared>, topic: &str, payload: Vec<u8>) {
    let topics = &shared.settings.topics;
    if topic == topics.start() {
        tokio::spawn(start_mission(shared.clone(), payload));
    } else if topic == topics.cancel() {
        let response = match shared.executive.running() {
            Some(running) => {
                running.cancel();
                Response {
                    command: "cancel",
                    accepted: true,
                    id: Some(running.id().to_string()),
                    tree: Some(running.tree().to_string()),
                    error: None,
                    port: None,
                }
            }
            None => Response::refused("cancel", None, "no mission is running"),
        };
        let shared = shared.clone();
        tokio::spawn(async move { respond(&shared, &response).await });
    }
}

async fn respond(shared: &Shared, response: &Response) {
    let payload = serde_json::to_string(response).unwrap_or_default();
    let _ = shared
        .client
        .publish(
            shared.settings.topics.response(),
            QoS::AtLeastOnce,
            false,
            payload,
        )
        .await;
}

async fn publish_mission(shared: &Shared, message: &MissionMessage) {
    if let Ok(mut last) = shared.last.lock() {
        *last = message.clone();
    }
    let payload = serde_json::to_string(message).unwrap_or_default();
    let _ = shared
        .client
        .publish(
            shared.settings.topics.mission(),
            QoS::AtLeastOnce,
            true,
            payload,
        )
        .await;
}

/// Checks a start command exactly as the HTTP API does, takes the robot for it (refused
/// while another mission runs), runs it and publishes its progress and report.
async fn start_mission(shared: Arc<Shared>, payload: Vec<u8>) {
    let command = match StartCommand::parse(&payload) {
        Ok(c) => c,
        Err(e) => return respond(&shared, &Response::refused("start", None, e)).await,
    };
    let executive = shared.executive.clone();
    let tree = command.tree.clone();
    let started = tokio::task::spawn_blocking(move || -> Result<Mission, Response> {
        let refuse = |e: String, port: Option<String>| Response {
            port,
            ..Response::refused("start", Some(&command.tree), e)
        };
        catalogue::check(
            &executive,
            &command.tree,
            command.main.as_deref(),
            &command.params,
        )
        .map_err(|e| match e {
            RequestError::BadParam { port, message } => {
                refuse(format!("{port}: {message}"), Some(port))
            }
            other => refuse(other.to_string(), None),
        })?;
        let options = RunOptions {
            main: command.main.clone(),
            ..RunOptions::default()
        };
        executive
            .start(&command.tree, command.params, options)
            .map_err(|e| refuse(e.to_string(), None))
    })
    .await;
    let mission = match started {
        Ok(Ok(mission)) => mission,
        Ok(Err(refusal)) => return respond(&shared, &refusal).await,
        Err(e) => {
            let refusal = Response::refused("start", Some(&tree), format!("start failed: {e}"));
            return respond(&shared, &refusal).await;
        }
    };
    let handle = mission.handle();
    let id = handle.id().to_string();
    let accepted = Response {
        command: "start",
        accepted: true,
        id: Some(id.clone()),
        tree: Some(tree.clone()),
        error: None,
        port: None,
    };
    respond(&shared, &accepted).await;
    publish_mission(
        &shared,
        &MissionMessage::running(&id, &tree, &handle.progress()),
    )
    .await;
    let mut run = tokio::task::spawn_blocking(move || run_to_end(mission));
    let report = loop {
        tokio::select! {
            ended = &mut run => break ended.ok().flatten(),
            _ = tokio::time::sleep(shared.settings.progress_period) => {
                let message = MissionMessage::running(&id, &tree, &handle.progress());
                publish_mission(&shared, &message).await;
            }
        }
    };
    match report {
        Some(report) => {
            let payload = serde_json::to_string(&report).unwrap_or_default();
            let _ = shared
                .client
                .publish(
                    shared.settings.topics.report(),
                    QoS::AtLeastOnce,
                    true,
                    payload,
                )
                .await;
            publish_mission(&shared, &MissionMessage::finished(&id, &tree, &report)).await;
        }
        None => {
            let mut message = MissionMessage::running(&id, &tree, &handle.progress());
            message.state = "failed";
            message.failure_message = Some("the mission runner stopped".into());
            publish_mission(&shared, &message).await;
        }
    }
}

/// Runs a mission on this blocking thread with a runtime of its own, as the HTTP API does.
fn run_to_end(mission: Mission) -> Option<MissionReport> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .ok()?;
    Some(runtime.block_on(mission.run()))
}

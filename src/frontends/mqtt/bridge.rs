//! The link itself: one task polls the broker connection (rumqttc reconnects after every
//! error), republishes discovery, availability and the mission's state on each
//! connection, and turns start and cancel commands into missions of the executive.
//!
//! Each mission is recorded in the semantic map as the HTTP API records its own (see
//! [`mission_log`]): running before the start is accepted, refreshed while it runs, its
//! report when it ends. A bridge that starts after a killed one publishes the mission it
//! left running as `interrupted`, so Home Assistant does not keep showing it running.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use rumqttc::{AsyncClient, Event, EventLoop, Packet, QoS};
use tokio::sync::watch;
use tokio::task::JoinHandle;

use super::discovery::configurations;
use super::messages::{MissionMessage, Response, StartCommand};
use super::settings::MqttSettings;
use crate::frontends::mission_log;
use crate::mission::catalogue::{self, RequestError};
use crate::mission::{Executive, Mission, MissionHandle, MissionReport, RunOptions};
use crate::semantic_map::MISSION_INTERRUPTED;

/// How long a retry waits after the connection fails.
const RECONNECT_WAIT: Duration = Duration::from_secs(1);
/// How long a stop waits for the running mission to end.
const STOP_WAIT: Duration = Duration::from_secs(10);
/// How long an answer or a report waits for room in the queue to the broker.
const SEND_WAIT: Duration = Duration::from_secs(5);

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
    /// Start commands being handled or missions running from them: a stop waits for them
    /// to publish their end.
    in_flight: watch::Sender<usize>,
}

impl MqttBridge {
    /// Marks the missions a killed server left running as interrupted (before any command
    /// can start one), then starts connecting (and reconnecting for as long as the bridge
    /// runs).
    pub async fn start(executive: Arc<Executive>, settings: MqttSettings) -> MqttBridge {
        let first = first_message(&executive).await;
        let (client, events) = AsyncClient::new(settings.options(), 64);
        let shared = Arc::new(Shared {
            executive,
            settings,
            client,
            last: Mutex::new(first),
            stopping: AtomicBool::new(false),
            in_flight: watch::Sender::new(0),
        });
        let (stop, stopped) = watch::channel(false);
        let task = tokio::spawn(poll(shared.clone(), events, stopped));
        MqttBridge { shared, stop, task }
    }

    /// Refuses new starts, cancels a running mission and waits (at most [`STOP_WAIT`]) for
    /// its report to be published, marks the robot unavailable and disconnects. Never
    /// waits on a broker that is gone: what cannot be sent is dropped.
    pub async fn shutdown(self) {
        self.shared.stopping.store(true, Ordering::SeqCst);
        // A start already past its check may take the robot a moment later: cancel
        // whatever runs until every start in flight has published its end.
        let deadline = tokio::time::Instant::now() + STOP_WAIT;
        while *self.shared.in_flight.borrow() > 0 || self.shared.executive.running().is_some() {
            if let Some(running) = self.shared.executive.running() {
                running.cancel();
            }
            if tokio::time::Instant::now() > deadline {
                break;
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        let topics = &self.shared.settings.topics;
        let client = &self.shared.client;
        let _ = client.try_publish(topics.availability(), QoS::AtLeastOnce, true, "offline");
        let _ = client.try_disconnect();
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

/// The mission message published first: the mission that ended last if it was
/// interrupted (its server was killed while it ran, so the broker may still say
/// `running`), else `idle`. Marks the missions left running interrupted first; that is
/// idempotent, so the HTTP API of the same `jamb serve` may have done it already.
async fn first_message(executive: &Arc<Executive>) -> MissionMessage {
    let executive = executive.clone();
    let found = tokio::task::spawn_blocking(move || {
        mission_log::interrupt_and_log(&executive, "jamb serve")?;
        mission_log::latest(&executive)
    })
    .await;
    match found {
        Ok(Ok(Some(record))) if record.outcome == MISSION_INTERRUPTED => {
            MissionMessage::interrupted(&record)
        }
        Ok(Ok(_)) => MissionMessage::idle(),
        Ok(Err(e)) => {
            eprintln!("mqtt: the semantic map's mission records: {e}");
            MissionMessage::idle()
        }
        Err(e) => {
            eprintln!("mqtt: the semantic map's mission records: {e}");
            MissionMessage::idle()
        }
    }
}

/// Counts a start command in flight until dropped.
struct InFlight(Arc<Shared>);

impl InFlight {
    fn new(shared: &Arc<Shared>) -> Self {
        shared.in_flight.send_modify(|n| *n += 1);
        InFlight(shared.clone())
    }
}

impl Drop for InFlight {
    fn drop(&mut self) {
        self.0.in_flight.send_modify(|n| *n = n.saturating_sub(1));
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
                if publish.retain {
                    // A retained command would be obeyed again on every reconnection.
                    let refusal = Response::refused(
                        "retained",
                        None,
                        format!("retained commands on {} are ignored", publish.topic),
                    );
                    let shared = shared.clone();
                    tokio::spawn(async move { respond(&shared, &refusal).await });
                } else {
                    on_command(&shared, &publish.topic, publish.payload.to_vec());
                }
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
    // Under the lock, so a mission ending meanwhile cannot be overtaken by this copy.
    if let Ok(last) = shared.last.lock() {
        let payload = serde_json::to_string(&*last).unwrap_or_default();
        let _ = client.try_publish(topics.mission(), QoS::AtLeastOnce, true, payload);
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
                Response::accepted("cancel", running.id(), running.tree())
            }
            None => Response::refused("cancel", None, "no mission is running"),
        };
        let shared = shared.clone();
        tokio::spawn(async move { respond(&shared, &response).await });
    }
}

async fn respond(shared: &Shared, response: &Response) {
    let payload = serde_json::to_string(response).unwrap_or_default();
    let sent = shared.client.publish(
        shared.settings.topics.response(),
        QoS::AtLeastOnce,
        false,
        payload,
    );
    let _ = tokio::time::timeout(SEND_WAIT, sent).await;
}

/// Records and publishes the mission's state. Never waits: while the broker is away the
/// message is dropped when the queue is full, and the latest is sent on reconnection.
fn publish_mission(shared: &Shared, message: &MissionMessage) {
    if let Ok(mut last) = shared.last.lock() {
        *last = message.clone();
        let payload = serde_json::to_string(message).unwrap_or_default();
        let _ = shared.client.try_publish(
            shared.settings.topics.mission(),
            QoS::AtLeastOnce,
            true,
            payload,
        );
    }
}

/// Checks a start command exactly as the HTTP API does, takes the robot for it (refused
/// while another mission runs), runs it and publishes its progress and report.
async fn start_mission(shared: Arc<Shared>, payload: Vec<u8>) {
    let _in_flight = InFlight::new(&shared);
    let command = match StartCommand::parse(&payload) {
        Ok(c) => c,
        Err(e) => return respond(&shared, &Response::refused("start", None, e)).await,
    };
    let executive = shared.executive.clone();
    let tree = command.tree.clone();
    let stopping = shared.clone();
    let started = tokio::task::spawn_blocking(move || -> Result<(Mission, i64), Response> {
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
        if stopping.stopping.load(Ordering::SeqCst) {
            return Err(refuse("jamb is stopping".into(), None));
        }
        let mission = executive
            .start(&command.tree, command.params, options)
            .map_err(|e| refuse(e.to_string(), None))?;
        // Durable before the start is accepted, as over HTTP: a server killed from now on
        // leaves a record the next one reports as interrupted. Refused (the mission
        // dropped, the robot freed) if it cannot be written, as HTTP refuses it.
        let started_unix = mission_log::unix_now();
        if let Err(e) = mission_log::begin(&executive, mission.id(), &command.tree, started_unix) {
            eprintln!("mqtt: mission {}: not recorded: {e}", mission.id());
            return Err(refuse(
                format!("the mission was not started: its record could not be written: {e}"),
                None,
            ));
        }
        Ok((mission, started_unix))
    })
    .await;
    let (mission, started_unix) = match started {
        Ok(Ok(started)) => started,
        Ok(Err(refusal)) => return respond(&shared, &refusal).await,
        Err(e) => {
            let refusal = Response::refused("start", Some(&tree), format!("start failed: {e}"));
            return respond(&shared, &refusal).await;
        }
    };
    let handle = mission.handle();
    let id = handle.id().to_string();
    respond(&shared, &Response::accepted("start", &id, &tree)).await;
    publish_mission(
        &shared,
        &MissionMessage::running(&id, &tree, &handle.progress()),
    );
    let mut run = tokio::task::spawn_blocking(move || run_to_end(mission));
    // A zero period would panic the interval; the settings' own checks never give one.
    let period = shared
        .settings
        .progress_period
        .max(Duration::from_millis(1));
    let mut progress_due = tokio::time::interval_at(tokio::time::Instant::now() + period, period);
    let mut seen_due = tokio::time::interval_at(
        tokio::time::Instant::now() + mission_log::SEEN_EVERY,
        mission_log::SEEN_EVERY,
    );
    for due in [&mut progress_due, &mut seen_due] {
        due.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    }
    let report = loop {
        tokio::select! {
            ended = &mut run => break ended.ok().flatten(),
            _ = progress_due.tick() => {
                let message = MissionMessage::running(&id, &tree, &handle.progress());
                publish_mission(&shared, &message);
            }
            _ = seen_due.tick() => refresh_record(&shared.executive, &id, &handle).await,
        }
    };
    let executive = shared.executive.clone();
    let (record_id, record_tree) = (id.clone(), tree.clone());
    match report {
        Some(report) => {
            let json = serde_json::to_value(&report).unwrap_or_else(|e| {
                serde_json::json!({
                    "outcome": mission_log::outcome_name(report.outcome),
                    "error": format!("report not serialisable: {e}"),
                })
            });
            let (outcome, stored) = (mission_log::outcome_name(report.outcome), json.clone());
            let _ = tokio::task::spawn_blocking(move || {
                mission_log::record_end(
                    &executive,
                    &record_id,
                    &record_tree,
                    outcome,
                    started_unix,
                    stored,
                )
            })
            .await;
            let sent = shared.client.publish(
                shared.settings.topics.report(),
                QoS::AtLeastOnce,
                true,
                json.to_string(),
            );
            let _ = tokio::time::timeout(SEND_WAIT, sent).await;
            publish_mission(&shared, &MissionMessage::finished(&id, &tree, &report));
        }
        None => {
            let why = "the mission runner stopped";
            let _ = tokio::task::spawn_blocking(move || {
                mission_log::record_end(
                    &executive,
                    &record_id,
                    &record_tree,
                    mission_log::OUTCOME_ERROR,
                    started_unix,
                    serde_json::json!({ "error": why }),
                )
            })
            .await;
            let mut message = MissionMessage::running(&id, &tree, &handle.progress());
            message.state = "failed";
            message.failure_message = Some(why.into());
            publish_mission(&shared, &message);
        }
    }
}

/// Refreshes a running mission's record with its progress, on a blocking thread (the
/// tree ticks on its own), so that after a crash it says how far the mission got.
async fn refresh_record(executive: &Arc<Executive>, id: &str, handle: &MissionHandle) {
    let (executive, id, progress) = (executive.clone(), id.to_string(), handle.progress());
    let refreshed = tokio::task::spawn_blocking(move || {
        mission_log::seen(&executive, &id, &progress)
            .map_err(|e| format!("mission {id}: progress not stored: {e}"))
    })
    .await;
    match refreshed {
        Ok(Ok(_)) => {}
        Ok(Err(e)) => eprintln!("mqtt: {e}"),
        Err(e) => eprintln!("mqtt: a mission's progress not stored: {e}"),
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

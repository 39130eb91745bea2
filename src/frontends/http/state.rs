//! The server's shared state and its mission registry: which mission runs now (one robot,
//! one mission), each recent mission's progress, trace and report.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Instant;

use serde::Serialize;
use tokio::sync::{broadcast, watch};

use super::auth::Auth;
use super::metrics::Metrics;
use super::tick_periods::{TickPeriods, TickRecorder};
use crate::frontends::mission_log;
use crate::mission::{CancelToken, Executive, Outcome, Progress};

/// Missions kept in memory (with their traces); older ones are read from the database.
pub const KEPT_MISSIONS: usize = 8;
/// Trace events kept per mission for late event-stream subscribers.
pub const KEPT_EVENTS: usize = 50_000;

/// Where a mission is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MissionStatus {
    Running,
    Success,
    Failure,
    Cancelled,
    /// The run could not complete (the tree stopped loading, the runner failed).
    Error,
    /// The server stopped (was killed) while the mission ran; a later server found it so.
    Interrupted,
}

impl MissionStatus {
    pub fn name(self) -> &'static str {
        match self {
            // The names the mission records store, from the one place every server takes them.
            MissionStatus::Running => crate::semantic_map::MISSION_RUNNING,
            MissionStatus::Success => mission_log::outcome_name(Outcome::Success),
            MissionStatus::Failure => mission_log::outcome_name(Outcome::Failure),
            MissionStatus::Cancelled => mission_log::outcome_name(Outcome::Cancelled),
            MissionStatus::Error => mission_log::OUTCOME_ERROR,
            MissionStatus::Interrupted => crate::semantic_map::MISSION_INTERRUPTED,
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        [
            MissionStatus::Running,
            MissionStatus::Success,
            MissionStatus::Failure,
            MissionStatus::Cancelled,
            MissionStatus::Error,
            MissionStatus::Interrupted,
        ]
        .into_iter()
        .find(|s| s.name() == name)
    }
}

/// A message of a mission's event stream.
#[derive(Debug, Clone)]
pub enum StreamMessage {
    /// One trace event as JSON.
    Trace(Arc<str>),
    /// The mission ended with this status.
    End(MissionStatus),
}

/// What changes while a mission runs.
#[derive(Debug)]
pub struct MissionLive {
    pub status: MissionStatus,
    pub progress: Progress,
    /// The trace so far (JSON lines), at most [`KEPT_EVENTS`].
    pub events: Vec<Arc<str>>,
    pub dropped_events: u64,
    pub report: Option<serde_json::Value>,
    pub error: Option<String>,
    pub finished_unix: Option<i64>,
    /// The tick periods' summary, once finished.
    pub tick_period: Option<TickPeriods>,
}

/// One mission started by this server.
#[derive(Debug)]
pub struct MissionEntry {
    pub id: String,
    /// The tree name the request gave.
    pub tree: String,
    pub main: Option<String>,
    pub started_unix: i64,
    pub cancel: CancelToken,
    live: Mutex<MissionLive>,
    /// Apart from `live`, so that the tick thread never waits for a reader of the view.
    ticks: Mutex<TickRecorder>,
    stream: broadcast::Sender<StreamMessage>,
    done: watch::Sender<bool>,
}

/// The answer of `GET /v1/missions/{id}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissionView {
    pub id: String,
    pub tree: String,
    pub status: MissionStatus,
    pub active_path: String,
    pub last_event: String,
    pub recoveries: u32,
    pub ticks: u64,
    pub started_unix: i64,
    /// When it ended; for an interrupted mission, when it was last seen running.
    pub finished_unix: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The full report (as `jamb run --json` prints it) once finished.
    pub report: Option<serde_json::Value>,
    /// How steadily the tree ticked (wall time), for a mission this server ran to its end.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tick_period: Option<TickPeriods>,
}

pub use crate::frontends::mission_log::unix_now;

impl MissionEntry {
    pub fn new(tree: &str, main: Option<String>) -> Arc<Self> {
        let (stream, _) = broadcast::channel(4096);
        let (done, _) = watch::channel(false);
        Arc::new(MissionEntry {
            id: uuid::Uuid::new_v4().to_string(),
            tree: tree.to_string(),
            main,
            started_unix: unix_now(),
            cancel: CancelToken::new(),
            live: Mutex::new(MissionLive {
                status: MissionStatus::Running,
                progress: Progress::default(),
                events: Vec::new(),
                dropped_events: 0,
                report: None,
                error: None,
                finished_unix: None,
                tick_period: None,
            }),
            ticks: Mutex::new(TickRecorder::default()),
            stream,
            done,
        })
    }

    pub fn live(&self) -> MutexGuard<'_, MissionLive> {
        self.live.lock().unwrap_or_else(|e| e.into_inner())
    }

    pub fn status(&self) -> MissionStatus {
        self.live().status
    }

    /// A root tick happened now; the period since the previous one (s).
    pub fn ticked(&self) -> Option<f64> {
        self.ticks
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .tick(Instant::now())
    }

    /// The progress after a leaf's event.
    pub fn set_progress(&self, progress: &Progress) {
        self.live().progress = progress.clone();
    }

    /// Records one trace event (JSON) and sends it to the stream's subscribers.
    pub fn push_event(&self, json: String) {
        let line: Arc<str> = Arc::from(json);
        let mut live = self.live();
        if live.events.len() < KEPT_EVENTS {
            live.events.push(line.clone());
        } else {
            live.dropped_events += 1;
        }
        // Sent under the lock so that a subscriber's backlog and stream neither miss
        // nor repeat an event. No subscriber is not an error.
        let _ = self.stream.send(StreamMessage::Trace(line));
    }

    /// The trace so far and a receiver of what follows (or the end status if finished).
    pub fn subscribe(
        &self,
    ) -> (
        Vec<Arc<str>>,
        broadcast::Receiver<StreamMessage>,
        Option<MissionStatus>,
    ) {
        let live = self.live();
        let receiver = self.stream.subscribe();
        let ended = (live.status != MissionStatus::Running).then_some(live.status);
        (live.events.clone(), receiver, ended)
    }

    /// Marks the mission finished and wakes everyone waiting for it.
    pub fn finish(
        &self,
        status: MissionStatus,
        report: Option<serde_json::Value>,
        error: Option<String>,
    ) {
        let tick_period = self
            .ticks
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .summary();
        {
            let mut live = self.live();
            live.tick_period = tick_period;
            live.status = status;
            live.report = report;
            live.error = error;
            live.finished_unix = Some(unix_now());
            let _ = self.stream.send(StreamMessage::End(status));
        }
        self.done.send_replace(true);
    }

    /// Resolves once the mission has finished.
    pub async fn finished(&self) {
        let mut rx = self.done.subscribe();
        // An error means the sender is gone, which only happens with the entry itself.
        let _ = rx.wait_for(|done| *done).await;
    }

    pub fn view(&self) -> MissionView {
        let live = self.live();
        MissionView {
            id: self.id.clone(),
            tree: self.tree.clone(),
            status: live.status,
            active_path: live.progress.active_path.clone(),
            last_event: live.progress.last_event.clone(),
            recoveries: live.progress.recoveries,
            ticks: live.progress.ticks,
            started_unix: self.started_unix,
            finished_unix: live.finished_unix,
            error: live.error.clone(),
            report: live.report.clone(),
            tick_period: live.tick_period,
        }
    }
}

/// The recent missions and the one running now.
#[derive(Debug, Default)]
pub struct Registry {
    recent: VecDeque<Arc<MissionEntry>>,
    current: Option<Arc<MissionEntry>>,
}

impl Registry {
    /// The running mission, if any.
    pub fn running(&self) -> Option<Arc<MissionEntry>> {
        self.current
            .as_ref()
            .filter(|m| m.status() == MissionStatus::Running)
            .cloned()
    }

    /// Makes `entry` the running mission; the caller checked that none runs.
    pub fn insert_running(&mut self, entry: Arc<MissionEntry>) {
        if self.recent.len() >= KEPT_MISSIONS {
            self.recent.pop_front();
        }
        self.recent.push_back(entry.clone());
        self.current = Some(entry);
    }

    pub fn get(&self, id: &str) -> Option<Arc<MissionEntry>> {
        self.recent.iter().find(|m| m.id == id).cloned()
    }

    /// The mission started last.
    pub fn latest(&self) -> Option<Arc<MissionEntry>> {
        self.recent.back().cloned()
    }

    /// The missions kept in memory, newest first.
    pub fn recent(&self) -> Vec<Arc<MissionEntry>> {
        self.recent.iter().rev().cloned().collect()
    }
}

/// Everything the handlers share.
#[derive(Clone)]
pub struct AppState {
    pub executive: Arc<Executive>,
    pub registry: Arc<Mutex<Registry>>,
    pub metrics: Arc<Metrics>,
    pub auth: Auth,
    pub allow_preempt: bool,
}

impl AppState {
    pub fn registry(&self) -> MutexGuard<'_, Registry> {
        self.registry.lock().unwrap_or_else(|e| e.into_inner())
    }
}

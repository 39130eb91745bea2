//! Watching a mission: an observer of the tree's events that keeps what a mission layer
//! shows (the active node path, the latest event, recoveries so far) and counts what the
//! report needs (per-skill starts and outcomes, the faults the tree recovered from).

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use crate::bt::{Observer, Status, TraceEvent};

/// What a running mission looks like now.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Progress {
    /// Path of the leaf running now (or last active).
    pub active_path: String,
    /// The latest event, e.g. `OpenDoor/.../Grasp: running -> failure (GraspMissed)`.
    pub last_event: String,
    /// Faults the tree has carried on from so far.
    pub recoveries: u32,
    /// Root ticks so far.
    pub ticks: u64,
}

/// Called with the progress on every tree event.
pub type EventSink = Box<dyn FnMut(&Progress, &TraceEvent) + Send>;

/// How often one skill ran and how it ended.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct SkillCount {
    pub started: u32,
    pub succeeded: u32,
    pub failed: u32,
    pub halted: u32,
}

/// One fault of a skill (a failure of a non-condition leaf).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fault {
    pub path: String,
    pub kind: String,
    pub reason: String,
    pub message: String,
    /// Tree time of the fault (s): the robot's time since the run started.
    pub time_s: f64,
}

/// The mission's observer. Only skills' failures are faults: condition leaves
/// (`IsDoorOpen`, ...) failing are answers, and built-in nodes (`AlwaysFailure`, scripts)
/// fail by design of the tree.
pub struct MissionObserver {
    /// Leaf kinds whose failures count as faults.
    actions: BTreeSet<String>,
    pub progress: Progress,
    pub skills: BTreeMap<String, SkillCount>,
    pub faults: Vec<Fault>,
    sink: Option<EventSink>,
}

impl MissionObserver {
    /// An observer; `actions` are the leaf kinds whose failures are faults.
    pub fn new(actions: BTreeSet<String>, sink: Option<EventSink>) -> Self {
        MissionObserver {
            actions,
            progress: Progress::default(),
            skills: BTreeMap::new(),
            faults: Vec::new(),
            sink,
        }
    }
}

impl Observer for MissionObserver {
    fn on_event(&mut self, e: &TraceEvent) {
        self.progress.ticks = e.tick;
        if !e.node.is_leaf {
            return;
        }
        let count = self.skills.entry(e.node.kind.clone()).or_default();
        if matches!(e.from, Status::Idle | Status::Skipped) && e.to != Status::Skipped {
            count.started += 1;
        }
        match e.to {
            Status::Success => count.succeeded += 1,
            Status::Failure => count.failed += 1,
            Status::Idle if e.halted => count.halted += 1,
            _ => {}
        }
        if e.to == Status::Running {
            self.progress.active_path = e.node.path.clone();
        }
        let reason = e.reason.as_ref().map(|r| r.code.clone());
        self.progress.last_event = format!(
            "{}: {} -> {}{}",
            e.node.path,
            e.from,
            e.to,
            reason
                .as_ref()
                .map(|r| format!(" ({r})"))
                .unwrap_or_default()
        );
        if e.to == Status::Failure && self.actions.contains(&e.node.kind) {
            let failure = e
                .reason
                .clone()
                .unwrap_or_else(|| crate::bt::Failure::code("Failed"));
            self.faults.push(Fault {
                path: e.node.path.clone(),
                kind: e.node.kind.clone(),
                reason: failure.code,
                message: failure.message,
                time_s: e.time.as_secs_f64(),
            });
            self.progress.recoveries = self.faults.len() as u32;
        }
        if let Some(sink) = self.sink.as_mut() {
            sink(&self.progress, e);
        }
    }
}

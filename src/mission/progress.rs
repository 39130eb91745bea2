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
    /// The main tree's top-level step the latest skill ran under ([`phase_of`]:
    /// `OpenDoor/Sequence/GraspHandle`); empty before any skill.
    pub phase: String,
    /// Tree time of the latest event (s): the robot's time since the run started.
    pub time_s: f64,
}

/// The phase a node path belongs to: the path down to the first node below the tree's
/// root that is not an auto-named `wrapper` (a built-in control or decorator named by its
/// kind, `Sequence` or `ForceSuccess#2`): a subtree, a named node or a skill.
pub fn phase_of<'a>(path: &'a str, wrappers: &BTreeSet<String>) -> &'a str {
    let mut end = 0;
    for (i, segment) in path.split('/').enumerate() {
        end += segment.len() + usize::from(i > 0);
        let kind = segment.split_once('#').map_or(segment, |(kind, _)| kind);
        if i >= 2 && !wrappers.contains(kind) {
            break;
        }
    }
    &path[..end.min(path.len())]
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
    /// Built-in control and decorator kinds, skipped when naming a phase.
    wrappers: BTreeSet<String>,
    pub progress: Progress,
    pub skills: BTreeMap<String, SkillCount>,
    pub faults: Vec<Fault>,
    sink: Option<EventSink>,
}

impl MissionObserver {
    /// An observer; `actions` are the leaf kinds whose failures are faults, `wrappers` the
    /// kinds [`phase_of`] looks through.
    pub fn new(
        actions: BTreeSet<String>,
        wrappers: BTreeSet<String>,
        sink: Option<EventSink>,
    ) -> Self {
        MissionObserver {
            actions,
            wrappers,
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
        self.progress.time_s = e.time.as_secs_f64();
        if !e.node.is_leaf {
            // Counts and the active path are the leaves'; watchers still see every change.
            if let Some(sink) = self.sink.as_mut() {
                sink(&self.progress, e);
            }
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
        if e.from == Status::Idle && self.actions.contains(&e.node.kind) {
            self.progress.phase = phase_of(&e.node.path, &self.wrappers).to_string();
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
                reason: failure.code.into_owned(),
                message: failure.message.into_owned(),
                time_s: e.time.as_secs_f64(),
            });
            self.progress.recoveries = self.faults.len() as u32;
        }
        if let Some(sink) = self.sink.as_mut() {
            sink(&self.progress, e);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_phase_is_the_main_trees_first_named_step() {
        let wrappers: BTreeSet<String> = ["Sequence", "Fallback", "ForceSuccess"]
            .map(String::from)
            .into();
        let phase = |path| phase_of(path, &wrappers);
        assert_eq!(
            phase("OpenDoor/Sequence/GraspHandle/Sequence/retry_grasp/Grasp"),
            "OpenDoor/Sequence/GraspHandle"
        );
        assert_eq!(
            phase("OpenDoor/Sequence/ForceSuccess#2/FindDoor/Fallback/LookAt"),
            "OpenDoor/Sequence/ForceSuccess#2/FindDoor"
        );
        assert_eq!(
            phase("OpenDoor/Sequence/Fallback/Sequence/RecallDoor"),
            "OpenDoor/Sequence/Fallback/Sequence/RecallDoor"
        );
        assert_eq!(
            phase("OpenDoor/Sequence/FeelCloser"),
            "OpenDoor/Sequence/FeelCloser"
        );
        assert_eq!(phase("T/Grasp"), "T/Grasp");
        assert_eq!(phase("T/Sequence/Sequence"), "T/Sequence/Sequence");
        assert_eq!(phase(""), "");
    }
}

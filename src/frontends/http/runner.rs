//! Starting, running and cancelling missions over HTTP. One robot, one mission (the
//! executive's slot decides): a request while one runs gets `409`, unless it asks to preempt
//! and the configuration allows it, in which case the running mission is cancelled (tree
//! halted, robot stopped) before the new one starts.
//!
//! A mission runs on a blocking tokio task with its own current-thread runtime: the
//! simulator's discrete-event clock wants a single-threaded executor, and the HTTP workers
//! stay free however long a skill computes.
//!
//! Its record in the semantic map (see [`mission_log`]) is written as running before the
//! start is acknowledged, refreshed every [`mission_log::SEEN_EVERY`] from an HTTP worker
//! (never from the tick thread), and replaced by the report when the run ends.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::Duration;

use super::error::ApiError;
use super::metrics::Metrics;
use super::state::{AppState, MissionEntry, MissionStatus};
use crate::bt::visual::TraceLine;
use crate::bt::{Observer, Status, TraceEvent};
use crate::frontends::mission_log;
use crate::mission::{BusyPolicy, Executive, Mission, MissionError, Outcome, Params, RunOptions};
use crate::robot::interface::Clock;

/// How long a preempting request or a cancel waits for the running mission to stop.
pub const STOP_WAIT: Duration = Duration::from_secs(30);

/// Forwards every trace event to the mission's stream and times skills in robot time.
struct StreamObserver {
    entry: Arc<MissionEntry>,
    metrics: Arc<Metrics>,
    clock: Arc<dyn Clock>,
    /// Robot time at which each running leaf (by node id) started.
    started: HashMap<usize, f64>,
}

impl Observer for StreamObserver {
    fn on_root_tick(&mut self, _tick: u64, _status: Status) {
        if let Some(period) = self.entry.ticked() {
            self.metrics.tick_period(period);
        }
    }

    fn on_event(&mut self, e: &TraceEvent) {
        if e.node.is_leaf {
            if e.to == Status::Running && e.from != Status::Running {
                self.started.insert(e.node.id, self.clock.now());
            } else if e.from == Status::Running && e.to != Status::Running {
                if let Some(t0) = self.started.remove(&e.node.id) {
                    self.metrics.skill_ran(&e.node.kind, self.clock.now() - t0);
                }
            }
        }
        if let Ok(json) = serde_json::to_string(&TraceLine::from_event(e)) {
            self.entry.push_event(json);
        }
    }
}

fn status_of(outcome: Outcome) -> MissionStatus {
    match outcome {
        Outcome::Success => MissionStatus::Success,
        Outcome::Failure => MissionStatus::Failure,
        Outcome::Cancelled => MissionStatus::Cancelled,
    }
}

/// Replaces the mission's running record with how it ended. The outcome stays readable in
/// memory if the database refuses it.
fn record_end(
    executive: &Executive,
    entry: &MissionEntry,
    status: MissionStatus,
    report: serde_json::Value,
) {
    mission_log::record_end(
        executive,
        &entry.id,
        &entry.tree,
        status.name(),
        entry.started_unix,
        report,
    );
}

/// Runs the mission to its end on this (blocking) thread, stores the report, then marks
/// the entry finished.
fn run_to_end(
    executive: &Executive,
    metrics: &Arc<Metrics>,
    entry: &Arc<MissionEntry>,
    mission: Mission,
) {
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            // Dropping the mission frees the executive's slot.
            drop(mission);
            let why = format!("runtime: {e}");
            record_end(
                executive,
                entry,
                MissionStatus::Error,
                serde_json::json!({ "error": why }),
            );
            metrics.mission_finished("error", None);
            entry.finish(MissionStatus::Error, None, Some(why));
            return;
        }
    };
    let report = runtime.block_on(mission.run());
    let status = status_of(report.outcome);
    let json = serde_json::to_value(&report).ok();
    let stored = json.clone().unwrap_or_else(
        || serde_json::json!({ "outcome": status.name(), "error": "report not serialisable" }),
    );
    record_end(executive, entry, status, stored);
    metrics.mission_finished(status.name(), Some(&report));
    entry.finish(status, json, None);
}

/// Runs `mission` for `entry` on its own blocking task.
fn launch(state: &AppState, entry: Arc<MissionEntry>, mission: Mission) {
    let executive = state.executive.clone();
    let metrics = state.metrics.clone();
    metrics.mission_started();
    let (run_entry, run_metrics) = (entry.clone(), metrics.clone());
    let task = tokio::task::spawn_blocking(move || {
        run_to_end(&executive, &run_metrics, &run_entry, mission)
    });
    tokio::spawn(refresh_record(state.executive.clone(), entry.clone()));
    let executive = state.executive.clone();
    tokio::spawn(async move {
        if let Err(join) = task.await {
            let why = format!("the mission runner stopped: {join}");
            let (record_exec, record_entry, report) = (
                executive.clone(),
                entry.clone(),
                serde_json::json!({ "error": why }),
            );
            let _ = tokio::task::spawn_blocking(move || {
                record_end(&record_exec, &record_entry, MissionStatus::Error, report)
            })
            .await;
            metrics.mission_finished("error", None);
            entry.finish(MissionStatus::Error, None, Some(why));
        }
    });
}

/// Refreshes the running mission's record every [`mission_log::SEEN_EVERY`] until it
/// ends, so that after a crash its record says how far it got and when it was last seen.
async fn refresh_record(executive: Arc<Executive>, entry: Arc<MissionEntry>) {
    let mut every = tokio::time::interval(mission_log::SEEN_EVERY);
    every.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    every.tick().await;
    loop {
        tokio::select! {
            _ = entry.finished() => return,
            _ = every.tick() => {}
        }
        let progress = entry.live().progress.clone();
        let (executive, id) = (executive.clone(), entry.id.clone());
        let refreshed =
            tokio::task::spawn_blocking(move || mission_log::seen(&executive, &id, &progress))
                .await;
        match refreshed {
            // Not running any more in the database: it has just ended.
            Ok(Ok(false)) => return,
            Ok(Ok(true)) => {}
            Ok(Err(e)) => eprintln!("mission {}: progress not stored: {e}", entry.id),
            Err(e) => eprintln!("mission {}: progress not stored: {e}", entry.id),
        }
    }
}

/// Cancels a running mission and waits (at most [`STOP_WAIT`]) until it has stopped.
pub async fn stop(entry: &MissionEntry) -> bool {
    entry.cancel.cancel();
    tokio::time::timeout(STOP_WAIT, entry.finished())
        .await
        .is_ok()
}

/// Starts a checked mission request through the executive's mission slot: refused (`409`)
/// while another mission runs, unless the request preempts and the server allows it.
pub async fn start(
    state: &AppState,
    tree: &str,
    main: Option<String>,
    params: Params,
    preempt: bool,
) -> Result<Arc<MissionEntry>, ApiError> {
    if preempt && !state.allow_preempt {
        if let Some(running) = state.executive.running() {
            return Err(ApiError::conflict(format!(
                "mission {} ({}) is running and this server does not allow preempting it (http.allow_preempt)",
                running.id(),
                running.tree()
            )));
        }
    }
    let entry = MissionEntry::new(tree, main.clone());
    let progress_entry = entry.clone();
    let options = RunOptions {
        main,
        on_event: Some(Box::new(move |p, _| progress_entry.set_progress(p))),
        observers: vec![Box::new(StreamObserver {
            entry: entry.clone(),
            metrics: state.metrics.clone(),
            clock: state.executive.services().robot.clock.clone(),
            started: HashMap::new(),
        })],
        cancel: Some(entry.cancel.clone()),
        id: Some(entry.id.clone()),
        ..RunOptions::default()
    };
    let policy = if preempt {
        BusyPolicy::Preempt
    } else {
        BusyPolicy::Refuse
    };
    let previous = state.registry().running();
    let mission = state
        .executive
        .start_with_policy(tree, params, options, policy, STOP_WAIT)
        .await
        .map_err(|e| match e {
            MissionError::Busy { .. } => ApiError::conflict(e.to_string()),
            MissionError::Setup(s) => ApiError::internal(s),
            MissionError::Tree(_) | MissionError::Params(_) => {
                ApiError::unprocessable(e.to_string())
            }
        })?;
    // A preempted mission has ended; its record is written a moment later.
    if let Some(previous) = previous.filter(|_| preempt) {
        let _ = tokio::time::timeout(STOP_WAIT, previous.finished()).await;
    }
    // Durable before the start is acknowledged: a server killed from now on leaves a record
    // the next one reports as interrupted. Dropping the mission frees the robot.
    let (executive, id, tree, started) = (
        state.executive.clone(),
        entry.id.clone(),
        entry.tree.clone(),
        entry.started_unix,
    );
    let recorded = match tokio::task::spawn_blocking(move || {
        mission_log::begin(&executive, &id, &tree, started).map_err(|e| e.to_string())
    })
    .await
    {
        Ok(result) => result,
        Err(join) => Err(join.to_string()),
    };
    if let Err(e) = recorded {
        drop(mission);
        return Err(ApiError::internal(format!(
            "the mission was not started: its record could not be written: {e}"
        )));
    }
    state.registry().insert_running(entry.clone());
    launch(state, entry.clone(), mission);
    Ok(entry)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The MQTT bridge records its missions with `mission_log`'s names: they must be these.
    #[test]
    fn recorded_outcomes_are_the_status_names() {
        for outcome in [Outcome::Success, Outcome::Failure, Outcome::Cancelled] {
            assert_eq!(
                status_of(outcome).name(),
                mission_log::outcome_name(outcome)
            );
        }
        assert_eq!(MissionStatus::Error.name(), mission_log::OUTCOME_ERROR);
    }
}

//! The durable record of the missions a server runs (the HTTP API, the MQTT bridge, the
//! ROS 2 action server), in the semantic map: written as running before a start is acknowledged,
//! refreshed with its progress while it runs, replaced by its report when it ends. A server
//! killed mid-mission leaves the record running; the next server on the same data
//! directory marks it interrupted as it starts, so the mission is neither forgotten nor
//! reported as running. Without a data directory nothing is recorded.

use std::time::Duration;

use crate::mission::{Executive, Outcome, Progress};
use crate::semantic_map::{MapError, MissionRecord};

/// How often a running mission's record is refreshed (its last-seen time and progress).
pub const SEEN_EVERY: Duration = Duration::from_secs(1);

/// Seconds since the Unix epoch.
pub fn unix_now() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0)
}

/// A running mission's progress as its record's report stores it.
pub fn progress_report(progress: &Progress) -> serde_json::Value {
    serde_json::json!({
        "active_path": progress.active_path,
        "last_event": progress.last_event,
        "recoveries": progress.recoveries,
        "ticks": progress.ticks,
        "phase": progress.phase,
        "time_s": progress.time_s,
    })
}

/// Records a mission as running, committed when this returns; `Ok(false)` without a map.
pub fn begin(
    executive: &Executive,
    id: &str,
    tree: &str,
    started_unix: i64,
) -> Result<bool, MapError> {
    let progress = progress_report(&Progress::default());
    executive
        .services()
        .with_map(|m| m.begin_mission(id, tree, started_unix, &progress))
        .transpose()
        .map(|done| done.is_some())
}

/// Refreshes a running mission's record; `Ok(false)` without a map or a running record.
pub fn seen(executive: &Executive, id: &str, progress: &Progress) -> Result<bool, MapError> {
    let report = progress_report(progress);
    executive
        .services()
        .with_map(|m| m.mission_seen(id, unix_now(), &report))
        .transpose()
        .map(|updated| updated.unwrap_or(false))
}

/// Stores a finished mission over its running record; `Ok(false)` without a map.
pub fn finish(executive: &Executive, record: &MissionRecord) -> Result<bool, MapError> {
    executive
        .services()
        .with_map(|m| m.store_mission(record))
        .transpose()
        .map(|stored| stored.is_some())
}

/// The outcome a finished run's record stores (the HTTP API's status names).
pub fn outcome_name(outcome: Outcome) -> &'static str {
    match outcome {
        Outcome::Success => "success",
        Outcome::Failure => "failure",
        Outcome::Cancelled => "cancelled",
    }
}

/// The outcome of a run that ended without a report (its runner failed).
pub const OUTCOME_ERROR: &str = "error";

/// Replaces a mission's running record with how it ended, now. A refusal is only said on
/// stderr: the server still reports the outcome it has in memory.
pub fn record_end(
    executive: &Executive,
    id: &str,
    tree: &str,
    outcome: &str,
    started_unix: i64,
    report: serde_json::Value,
) {
    let record = MissionRecord {
        id: id.to_string(),
        tree: tree.to_string(),
        outcome: outcome.to_string(),
        started_unix,
        finished_unix: unix_now(),
        report,
    };
    if let Err(e) = finish(executive, &record) {
        eprintln!("mission {id}: report not stored: {e}");
    }
}

/// The mission that ended last (interrupted ones included); `Ok(None)` without a map.
pub fn latest(executive: &Executive) -> Result<Option<MissionRecord>, MapError> {
    executive
        .services()
        .with_map(|m| m.latest_mission())
        .transpose()
        .map(Option::flatten)
}

/// Marks the missions a previous process left running as interrupted and returns them
/// (none without a map). Each server calls it as it starts; a mission this process runs
/// already is left alone, so `serve --http --mqtt` may call it twice.
pub fn interrupt_left_running(executive: &Executive) -> Result<Vec<MissionRecord>, MapError> {
    executive
        .services()
        // Under the map's lock: a mission of this process that has taken the robot is
        // excluded, and one that takes it after this look records its start only after.
        .with_map(|m| {
            let current = executive.running().map(|r| r.id().to_string());
            m.interrupt_running_missions(current.as_deref())
        })
        .transpose()
        .map(Option::unwrap_or_default)
}

/// [`interrupt_left_running`], saying on stderr what it found (`who` names the server).
pub fn interrupt_and_log(executive: &Executive, who: &str) -> Result<(), MapError> {
    for record in interrupt_left_running(executive)? {
        eprintln!(
            "{who}: mission {} ({}) was interrupted: its server stopped while it ran (last seen {} s after its start)",
            record.id,
            record.tree,
            record.finished_unix - record.started_unix
        );
    }
    Ok(())
}

//! Missions read back from the semantic map's database (see
//! [`crate::frontends::mission_log`], which writes them), so a restarted server still
//! answers `GET /v1/missions` and `GET /v1/missions/{id}` for them, an interrupted one
//! included. Without a data directory nothing is stored.

use super::state::{MissionStatus, MissionView};
use crate::mission::Executive;
use crate::semantic_map::{MapError, MissionRecord};

fn text(report: &serde_json::Value, key: &str) -> Option<String> {
    report.get(key).and_then(|v| v.as_str()).map(str::to_string)
}

/// The view of a stored mission: a finished one's report, or an interrupted one's last
/// progress with an error saying why it has no report.
pub fn view_of(record: MissionRecord) -> MissionView {
    let status = MissionStatus::from_name(&record.outcome).unwrap_or(MissionStatus::Error);
    let over = !matches!(status, MissionStatus::Running | MissionStatus::Interrupted);
    let report = &record.report;
    let recoveries = match report.get("recoveries") {
        Some(serde_json::Value::Array(r)) => r.len() as u32,
        Some(n) => n.as_u64().map_or(0, |n| n.min(u64::from(u32::MAX)) as u32),
        None => 0,
    };
    let ticks = report.get("ticks").and_then(|v| v.as_u64()).unwrap_or(0);
    let active_path = text(report, "active_path")
        .or_else(|| text(report, "failed_at"))
        .unwrap_or_default();
    let error = (status == MissionStatus::Interrupted).then(|| {
        format!(
            "interrupted: the server stopped while the mission ran, {} s after its start; \
             it has no report",
            record.finished_unix - record.started_unix
        )
    });
    MissionView {
        status,
        active_path,
        last_event: text(report, "last_event").unwrap_or_default(),
        recoveries,
        ticks,
        started_unix: record.started_unix,
        finished_unix: (status != MissionStatus::Running).then_some(record.finished_unix),
        error,
        report: over.then_some(record.report),
        tick_period: None,
        id: record.id,
        tree: record.tree,
    }
}

/// A stored mission (`latest` is the last one that ended).
pub fn load(executive: &Executive, id: &str) -> Result<Option<MissionView>, MapError> {
    let found = executive
        .services()
        .with_map(|m| {
            if id == "latest" {
                m.latest_mission()
            } else {
                m.mission(id)
            }
        })
        .transpose()?
        .flatten();
    Ok(found.map(view_of))
}

/// The `limit` missions started last, newest first (none without a database).
pub fn recent(executive: &Executive, limit: usize) -> Result<Vec<MissionView>, MapError> {
    let found = executive
        .services()
        .with_map(|m| m.recent_missions(limit))
        .transpose()?
        .unwrap_or_default();
    Ok(found.into_iter().map(view_of).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_interrupted_record_shows_its_last_progress_and_why_it_has_no_report() {
        let record = MissionRecord {
            id: "m".into(),
            tree: "open_door".into(),
            outcome: "interrupted".into(),
            started_unix: 100,
            finished_unix: 107,
            report: serde_json::json!({
                "active_path": "OpenDoor/Grasp", "last_event": "e", "recoveries": 2, "ticks": 300
            }),
        };
        let view = view_of(record);
        assert_eq!(view.status, MissionStatus::Interrupted);
        assert_eq!(
            (view.active_path.as_str(), view.recoveries, view.ticks),
            ("OpenDoor/Grasp", 2, 300)
        );
        assert_eq!(view.finished_unix, Some(107));
        assert_eq!(view.report, None);
        assert!(view.error.unwrap().contains("7 s after its start"));
    }
}

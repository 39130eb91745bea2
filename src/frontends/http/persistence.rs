//! Finished missions in the semantic map's database, so a restarted server still answers
//! `GET /v1/missions/{id}` for them. Without a data directory nothing is stored.

use super::state::{MissionStatus, MissionView};
use crate::mission::Executive;
use crate::semantic_map::{MapError, MissionRecord};

/// Stores a finished mission; `Ok(false)` when there is no database.
pub fn store(executive: &Executive, record: &MissionRecord) -> Result<bool, MapError> {
    executive
        .services()
        .with_map(|m| m.store_mission(record))
        .transpose()
        .map(|stored| stored.is_some())
}

fn view_of(record: MissionRecord) -> MissionView {
    let active = record
        .report
        .get("failed_at")
        .and_then(|v| v.as_str())
        .unwrap_or_default()
        .to_string();
    let recoveries = record
        .report
        .get("recoveries")
        .and_then(|v| v.as_array())
        .map_or(0, |r| r.len() as u32);
    let ticks = record
        .report
        .get("ticks")
        .and_then(|v| v.as_u64())
        .unwrap_or(0);
    MissionView {
        id: record.id,
        tree: record.tree,
        status: MissionStatus::from_name(&record.outcome).unwrap_or(MissionStatus::Error),
        active_path: active,
        last_event: String::new(),
        recoveries,
        ticks,
        started_unix: record.started_unix,
        finished_unix: Some(record.finished_unix),
        error: None,
        report: Some(record.report),
    }
}

/// A stored mission (`latest` is the last finished one).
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

//! The missions a server ran, so a restarted mission API still answers for them.
//!
//! A record's life: [`SemanticMap::begin_mission`] writes it as `running` when the mission
//! starts (durably, before the start is acknowledged), [`SemanticMap::mission_seen`]
//! refreshes its progress while it runs, [`SemanticMap::store_mission`] replaces it with
//! the finished report. A process killed in between leaves it `running`;
//! [`SemanticMap::interrupt_running_missions`], called when a server starts, turns every
//! such record into `interrupted`, keeping when it was last seen.

use rusqlite::{params, OptionalExtension, Row};

use super::{MapError, SemanticMap};

/// The outcome of a mission that has not ended (yet).
pub const MISSION_RUNNING: &str = "running";
/// The outcome of a mission whose process stopped (was killed) before it ended.
pub const MISSION_INTERRUPTED: &str = "interrupted";

/// One mission as stored: its report is the JSON the mission layer reads (for a running
/// or interrupted one, its progress when last seen).
#[derive(Debug, Clone, PartialEq)]
pub struct MissionRecord {
    pub id: String,
    pub tree: String,
    /// `success`, `failure`, `cancelled`, `error`, [`MISSION_RUNNING`] or [`MISSION_INTERRUPTED`].
    pub outcome: String,
    pub started_unix: i64,
    /// When it ended; for a running or interrupted mission, when it was last seen running.
    pub finished_unix: i64,
    pub report: serde_json::Value,
}

impl MissionRecord {
    /// Whether the mission has ended, one way or another (interrupted included).
    pub fn is_over(&self) -> bool {
        self.outcome != MISSION_RUNNING
    }
}

const COLUMNS: &str = "id, tree, outcome, started_unix, finished_unix, report";

fn from_row(row: &Row<'_>) -> rusqlite::Result<(MissionRecord, String)> {
    Ok((
        MissionRecord {
            id: row.get(0)?,
            tree: row.get(1)?,
            outcome: row.get(2)?,
            started_unix: row.get(3)?,
            finished_unix: row.get(4)?,
            report: serde_json::Value::Null,
        },
        row.get(5)?,
    ))
}

fn decode((mut record, report): (MissionRecord, String)) -> Result<MissionRecord, MapError> {
    record.report = serde_json::from_str(&report)?;
    Ok(record)
}

fn check_id(id: &str) -> Result<(), MapError> {
    if id.trim().is_empty() {
        return Err(MapError::InvalidRecord {
            id: id.to_string(),
            why: "empty mission id".into(),
        });
    }
    Ok(())
}

impl SemanticMap {
    /// Records a mission that starts now as [`MISSION_RUNNING`], with `progress` as its report;
    /// committed (and synced) when this returns. Refuses an id already stored.
    pub fn begin_mission(
        &mut self,
        id: &str,
        tree: &str,
        started_unix: i64,
        progress: &serde_json::Value,
    ) -> Result<(), MapError> {
        check_id(id)?;
        let report = serde_json::to_string(progress)?;
        let tx = self.conn.transaction()?;
        tx.execute(
            &format!("INSERT INTO missions ({COLUMNS}) VALUES (?1, ?2, ?3, ?4, ?4, ?5)"),
            params![id, tree, MISSION_RUNNING, started_unix, report],
        )?;
        tx.commit()?;
        Ok(())
    }

    /// Refreshes a running mission's progress and last-seen time; `Ok(false)` when no
    /// running mission has that id (it has finished, or was never begun).
    pub fn mission_seen(
        &mut self,
        id: &str,
        seen_unix: i64,
        progress: &serde_json::Value,
    ) -> Result<bool, MapError> {
        let report = serde_json::to_string(progress)?;
        let changed = self.conn.execute(
            "UPDATE missions SET finished_unix = ?2, report = ?3 WHERE id = ?1 AND outcome = ?4",
            params![id, seen_unix, report, MISSION_RUNNING],
        )?;
        Ok(changed > 0)
    }

    /// Marks every mission still [`MISSION_RUNNING`] as [`MISSION_INTERRUPTED`] (their last-seen time
    /// stays), in one transaction, and returns them; `except` names the mission this process
    /// runs now, if any, which is left running. A server calls it as it starts: no mission
    /// of a previous process can still be running.
    pub fn interrupt_running_missions(
        &mut self,
        except: Option<&str>,
    ) -> Result<Vec<MissionRecord>, MapError> {
        let tx = self.conn.transaction()?;
        let rows = {
            let mut select = tx.prepare(&format!(
                "SELECT {COLUMNS} FROM missions WHERE outcome = ?1 AND id IS NOT ?2 ORDER BY started_unix, rowid"
            ))?;
            let rows = select
                .query_map(params![MISSION_RUNNING, except], from_row)?
                .collect::<Result<Vec<_>, _>>()?;
            rows
        };
        tx.execute(
            "UPDATE missions SET outcome = ?1 WHERE outcome = ?2 AND id IS NOT ?3",
            params![MISSION_INTERRUPTED, MISSION_RUNNING, except],
        )?;
        tx.commit()?;
        rows.into_iter()
            .map(|row| {
                decode(row).map(|mut r| {
                    r.outcome = MISSION_INTERRUPTED.to_string();
                    r
                })
            })
            .collect()
    }

    /// The `limit` missions started last, newest first.
    pub fn recent_missions(&self, limit: usize) -> Result<Vec<MissionRecord>, MapError> {
        let mut select = self.conn.prepare(&format!(
            "SELECT {COLUMNS} FROM missions ORDER BY started_unix DESC, rowid DESC LIMIT ?1"
        ))?;
        let limit = i64::try_from(limit).unwrap_or(i64::MAX);
        let rows = select
            .query_map([limit], from_row)?
            .collect::<Result<Vec<_>, _>>()?;
        rows.into_iter().map(decode).collect()
    }

    /// Stores (or replaces) a finished mission, in one transaction.
    pub fn store_mission(&mut self, mission: &MissionRecord) -> Result<(), MapError> {
        check_id(&mission.id)?;
        let report = serde_json::to_string(&mission.report)?;
        let tx = self.conn.transaction()?;
        tx.execute(
            &format!("INSERT OR REPLACE INTO missions ({COLUMNS}) VALUES (?1, ?2, ?3, ?4, ?5, ?6)"),
            params![
                mission.id,
                mission.tree,
                mission.outcome,
                mission.started_unix,
                mission.finished_unix,
                report
            ],
        )?;
        tx.commit()?;
        Ok(())
    }

    /// A stored mission by id.
    pub fn mission(&self, id: &str) -> Result<Option<MissionRecord>, MapError> {
        let row = self
            .conn
            .query_row(
                &format!("SELECT {COLUMNS} FROM missions WHERE id = ?1"),
                [id],
                from_row,
            )
            .optional()?;
        row.map(decode).transpose()
    }

    /// The most recently ended mission (interrupted ones included), if any.
    pub fn latest_mission(&self) -> Result<Option<MissionRecord>, MapError> {
        let row = self
            .conn
            .query_row(
                &format!(
                    "SELECT {COLUMNS} FROM missions WHERE outcome <> ?1 \
                     ORDER BY finished_unix DESC, rowid DESC LIMIT 1"
                ),
                [MISSION_RUNNING],
                from_row,
            )
            .optional()?;
        row.map(decode).transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(id: &str, finished: i64) -> MissionRecord {
        MissionRecord {
            id: id.into(),
            tree: "OpenDoor".into(),
            outcome: "success".into(),
            started_unix: finished - 3,
            finished_unix: finished,
            report: serde_json::json!({ "outcome": "success", "ticks": 12 }),
        }
    }

    #[test]
    fn a_stored_mission_reads_back_and_the_latest_is_the_last_finished() {
        let dir = std::env::temp_dir().join(format!("jamb-map-missions-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut map = SemanticMap::open_in(&dir).unwrap();
        assert_eq!(map.latest_mission().unwrap(), None);
        map.store_mission(&record("a", 100)).unwrap();
        map.store_mission(&record("b", 200)).unwrap();
        drop(map);
        let map = SemanticMap::open_in(&dir).unwrap();
        assert_eq!(map.mission("a").unwrap(), Some(record("a", 100)));
        assert_eq!(map.mission("zzz").unwrap(), None);
        assert_eq!(
            map.latest_mission().unwrap().map(|m| m.id),
            Some("b".into())
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_database_made_before_the_missions_table_gains_it_and_keeps_its_rows() {
        let dir = std::env::temp_dir().join(format!("jamb-map-migrate-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(super::super::DATABASE_FILE);
        {
            let conn = rusqlite::Connection::open(&path).unwrap();
            conn.execute_batch(
                "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
                 INSERT INTO meta VALUES ('schema_version', '1'), ('note', 'old');",
            )
            .unwrap();
        }
        let mut map = SemanticMap::open(&path).unwrap();
        assert_eq!(map.meta("note").unwrap().as_deref(), Some("old"));
        map.store_mission(&record("c", 5)).unwrap();
        assert_eq!(map.mission("c").unwrap().map(|m| m.finished_unix), Some(5));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_mission_left_running_becomes_interrupted_with_its_last_progress() {
        let dir = std::env::temp_dir().join(format!("jamb-map-interrupt-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut map = SemanticMap::open_in(&dir).unwrap();
        let start = serde_json::json!({ "ticks": 0 });
        map.begin_mission("k", "OpenDoor", 10, &start).unwrap();
        assert!(map.begin_mission("k", "OpenDoor", 11, &start).is_err());
        let seen = serde_json::json!({ "ticks": 40, "active_path": "OpenDoor/Grasp" });
        assert!(map.mission_seen("k", 14, &seen).unwrap());
        assert!(!map.mission_seen("nobody", 14, &seen).unwrap());
        map.store_mission(&record("done", 12)).unwrap();
        // Running missions are not "latest": that is the last one that ended.
        assert_eq!(
            map.latest_mission().unwrap().map(|m| m.id),
            Some("done".into())
        );
        let running = map.mission("k").unwrap().unwrap();
        assert!(!running.is_over());
        drop(map);

        let mut map = SemanticMap::open_in(&dir).unwrap();
        // The mission this process runs is not taken for one a killed process left.
        assert!(map
            .interrupt_running_missions(Some("k"))
            .unwrap()
            .is_empty());
        let interrupted = map.interrupt_running_missions(None).unwrap();
        assert_eq!(interrupted.len(), 1);
        let k = map.mission("k").unwrap().unwrap();
        assert_eq!(interrupted[0], k);
        assert_eq!(k.outcome, MISSION_INTERRUPTED);
        assert_eq!((k.started_unix, k.finished_unix), (10, 14));
        assert_eq!(k.report, seen);
        // A finished mission is left alone, and an interrupted one is no longer updated.
        assert_eq!(map.mission("done").unwrap(), Some(record("done", 12)));
        assert!(!map.mission_seen("k", 20, &start).unwrap());
        assert!(map.interrupt_running_missions(None).unwrap().is_empty());
        assert_eq!(
            map.latest_mission().unwrap().map(|m| m.id),
            Some("k".into())
        );
        let ids: Vec<String> = map
            .recent_missions(5)
            .unwrap()
            .into_iter()
            .map(|m| m.id)
            .collect();
        assert_eq!(ids, ["k", "done"]);
        assert_eq!(map.recent_missions(1).unwrap().len(), 1);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_empty_id_is_refused() {
        let dir = std::env::temp_dir().join(format!("jamb-map-noid-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut map = SemanticMap::open_in(&dir).unwrap();
        assert!(map.store_mission(&record(" ", 1)).is_err());
        assert!(map
            .begin_mission("", "OpenDoor", 1, &serde_json::Value::Null)
            .is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}

//! Finished missions' reports, so a restarted mission API still answers for them.

use rusqlite::{params, OptionalExtension, Row};

use super::{MapError, SemanticMap};

/// One finished mission as stored: its report is the JSON the mission layer reads.
#[derive(Debug, Clone, PartialEq)]
pub struct MissionRecord {
    pub id: String,
    pub tree: String,
    /// `success`, `failure` or `cancelled`.
    pub outcome: String,
    pub started_unix: i64,
    pub finished_unix: i64,
    pub report: serde_json::Value,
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

impl SemanticMap {
    /// Stores (or replaces) a finished mission, in one transaction.
    pub fn store_mission(&mut self, mission: &MissionRecord) -> Result<(), MapError> {
        if mission.id.trim().is_empty() {
            return Err(MapError::InvalidRecord {
                id: mission.id.clone(),
                why: "empty mission id".into(),
            });
        }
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

    /// The most recently finished mission, if any.
    pub fn latest_mission(&self) -> Result<Option<MissionRecord>, MapError> {
        let row = self
            .conn
            .query_row(
                &format!(
                    "SELECT {COLUMNS} FROM missions ORDER BY finished_unix DESC, rowid DESC LIMIT 1"
                ),
                [],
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
    fn an_empty_id_is_refused() {
        let dir = std::env::temp_dir().join(format!("jamb-map-noid-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut map = SemanticMap::open_in(&dir).unwrap();
        assert!(map.store_mission(&record(" ", 1)).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}

//! The semantic map (thesis 6.9): a persistent store of the home's doors — class,
//! handle pose, learned model, last trajectory, opening reached, when last opened,
//! how often it failed — and of the experience store of priors (thesis 6.7).
//!
//! SQLite in WAL mode: every write is one transaction, a crash mid-write loses
//! nothing already committed, and readers may run while a writer works.

mod doors;
mod error;
mod experiences;
mod migrate;
mod missions;
pub mod record;
mod schema;
mod yaml;

use std::path::{Path, PathBuf};

use rusqlite::Connection;

pub use error::MapError;
pub use missions::{MissionRecord, MISSION_INTERRUPTED, MISSION_RUNNING};
pub use record::{DoorRecord, HandlePose, MapDocument};
pub use schema::SCHEMA_VERSION;

/// File name of the database inside the data directory.
pub const DATABASE_FILE: &str = "semantic_map.sqlite";

/// An open semantic map.
#[derive(Debug)]
pub struct SemanticMap {
    conn: Connection,
    path: PathBuf,
}

impl SemanticMap {
    /// Opens or creates the map database file.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, MapError> {
        let path = path.as_ref().to_path_buf();
        let conn = schema::open_connection(&path)?;
        let mut map = SemanticMap { conn, path };
        map.migrate()?;
        Ok(map)
    }

    /// Opens or creates `DATA_DIR/semantic_map.sqlite`.
    pub fn open_in(data_dir: impl AsRef<Path>) -> Result<Self, MapError> {
        Self::open(data_dir.as_ref().join(DATABASE_FILE))
    }

    /// The database file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// SQLite's own consistency check; `Ok(())` when it reports `ok`.
    pub fn integrity_check(&self) -> Result<(), MapError> {
        let report: String = self
            .conn
            .query_row("PRAGMA integrity_check", [], |r| r.get(0))?;
        if report == "ok" {
            Ok(())
        } else {
            Err(MapError::InvalidRecord {
                id: "<database>".into(),
                why: report,
            })
        }
    }

    /// A free-form value of the `meta` table.
    pub fn meta(&self, key: &str) -> Result<Option<String>, MapError> {
        use rusqlite::OptionalExtension;
        Ok(self
            .conn
            .query_row("SELECT value FROM meta WHERE key = ?1", [key], |r| r.get(0))
            .optional()?)
    }
}

//! Opening the database: WAL journal, full sync, the schema.

use std::path::Path;
use std::time::Duration;

use rusqlite::Connection;

use super::MapError;

/// Schema version stored in `meta`.
pub const SCHEMA_VERSION: i64 = 1;

const SCHEMA: &str = "
CREATE TABLE IF NOT EXISTS meta (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS doors (
    id               TEXT PRIMARY KEY,
    class            TEXT NOT NULL,
    x                REAL NOT NULL,
    y                REAL NOT NULL,
    z                REAL NOT NULL,
    orientation      TEXT NOT NULL,
    model            TEXT,
    parameters       TEXT,
    trajectory       TEXT NOT NULL,
    opening          REAL,
    last_opened_unix INTEGER,
    failures         INTEGER NOT NULL DEFAULT 0,
    self_closing     INTEGER,
    opens            TEXT
);
CREATE INDEX IF NOT EXISTS doors_by_class ON doors(class);
CREATE TABLE IF NOT EXISTS experiences (
    id        INTEGER PRIMARY KEY AUTOINCREMENT,
    class     TEXT NOT NULL,
    openings  INTEGER NOT NULL,
    points    TEXT NOT NULL,
    selection TEXT NOT NULL,
    opening_starts TEXT
);
CREATE INDEX IF NOT EXISTS experiences_by_class ON experiences(class);
CREATE TABLE IF NOT EXISTS missions (
    id            TEXT PRIMARY KEY,
    tree          TEXT NOT NULL,
    outcome       TEXT NOT NULL,
    started_unix  INTEGER NOT NULL,
    finished_unix INTEGER NOT NULL,
    report        TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS missions_by_finish ON missions(finished_unix);
";

/// Columns added since version 1 (table, column, type), for databases created before them.
const ADDED_COLUMNS: [(&str, &str, &str); 3] = [
    ("experiences", "opening_starts", "TEXT"),
    ("doors", "self_closing", "INTEGER"),
    ("doors", "opens", "TEXT"),
];

/// Adds each of [`ADDED_COLUMNS`] a database lacks.
fn add_missing_columns(conn: &Connection) -> Result<(), MapError> {
    for (table, column, kind) in ADDED_COLUMNS {
        let has: bool = conn.query_row(
            "SELECT COUNT(*) > 0 FROM pragma_table_info(?1) WHERE name = ?2",
            [table, column],
            |r| r.get(0),
        )?;
        if !has {
            conn.execute_batch(&format!("ALTER TABLE {table} ADD COLUMN {column} {kind}"))?;
        }
    }
    Ok(())
}

/// Opens (creating if needed) the database at `path` in WAL mode.
///
/// Every statement of the schema is `IF NOT EXISTS`, so a database made before a table was
/// added gains it on the next open and keeps its rows.
///
/// WAL lets readers run while a writer commits; `synchronous = FULL` makes every
/// committed transaction durable; a writer killed mid-transaction leaves only an
/// uncommitted WAL tail, which SQLite discards on the next open.
pub fn open_connection(path: &Path) -> Result<Connection, MapError> {
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|source| MapError::Io {
            path: parent.display().to_string(),
            source,
        })?;
    }
    let conn = Connection::open(path)?;
    conn.busy_timeout(Duration::from_secs(10))?;
    let mode: String = conn.query_row("PRAGMA journal_mode = WAL", [], |r| r.get(0))?;
    if !mode.eq_ignore_ascii_case("wal") {
        return Err(MapError::Sqlite(rusqlite::Error::InvalidQuery));
    }
    conn.execute_batch("PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;")?;
    conn.execute_batch(SCHEMA)?;
    add_missing_columns(&conn)?;
    conn.execute(
        "INSERT OR IGNORE INTO meta(key, value) VALUES ('schema_version', ?1)",
        [SCHEMA_VERSION.to_string()],
    )?;
    Ok(conn)
}

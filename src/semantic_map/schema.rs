//! Opening the database: WAL journal, full sync, the schema.

use std::path::Path;
use std::time::Duration;

use rusqlite::Connection;

use super::MapError;

/// Schema version stored in `meta`.
/// 2: a door's model posterior (`doors.posterior`) and an experience's door geometry
/// (`experiences.geometry`), filled in for older rows on open.
pub const SCHEMA_VERSION: i64 = 2;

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
    opens            TEXT,
    posterior        TEXT
);
CREATE INDEX IF NOT EXISTS doors_by_class ON doors(class);
CREATE TABLE IF NOT EXISTS experiences (
    id        INTEGER PRIMARY KEY AUTOINCREMENT,
    class     TEXT NOT NULL,
    openings  INTEGER NOT NULL,
    points    TEXT NOT NULL,
    selection TEXT NOT NULL,
    opening_starts TEXT,
    geometry  TEXT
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
const ADDED_COLUMNS: [(&str, &str, &str); 5] = [
    ("experiences", "opening_starts", "TEXT"),
    ("doors", "self_closing", "INTEGER"),
    ("doors", "opens", "TEXT"),
    ("doors", "posterior", "TEXT"),
    ("experiences", "geometry", "TEXT"),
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
    // `schema_version` is written by the migration ([`mark_current`]), after it has read
    // which version the rows are of.
    Ok(conn)
}

/// The `schema_version` a database was written with (1 when it predates the key's updates).
pub fn stored_version(conn: &Connection) -> Result<i64, MapError> {
    let text: Option<String> = conn
        .query_row(
            "SELECT value FROM meta WHERE key = 'schema_version'",
            [],
            |r| r.get(0),
        )
        .ok();
    Ok(text.and_then(|t| t.parse().ok()).unwrap_or(1))
}

/// Records that the database now holds [`SCHEMA_VERSION`]'s data.
pub fn mark_current(conn: &Connection) -> Result<(), MapError> {
    conn.execute(
        "INSERT OR REPLACE INTO meta(key, value) VALUES ('schema_version', ?1)",
        [SCHEMA_VERSION.to_string()],
    )?;
    Ok(())
}

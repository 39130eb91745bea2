//! Errors of the semantic map.

use thiserror::Error;

/// Why a semantic-map operation failed.
#[derive(Debug, Error)]
pub enum MapError {
    #[error("database: {0}")]
    Sqlite(#[from] rusqlite::Error),
    #[error("stored value is not valid JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error("YAML: {0}")]
    Yaml(String),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("unknown door class {0:?}")]
    UnknownClass(String),
    #[error("unknown model kind {0:?}")]
    UnknownModel(String),
    #[error("invalid door record {id:?}: {why}")]
    InvalidRecord { id: String, why: String },
    #[error("no door with id {0:?}")]
    NoSuchDoor(String),
}

//! The one error type of the perception module: every bad input is named here, so callers
//! (skills, the CLI) can tell "no points in the box" from "the plane is degenerate".

use thiserror::Error;

/// What went wrong while processing a frame.
#[derive(Debug, Error)]
pub enum PerceptionError {
    /// An input that must contain points had none (after dropping non-finite points).
    #[error("{stage}: no finite points (got {got}, need at least {need})")]
    TooFewPoints {
        /// The stage that refused the input.
        stage: &'static str,
        /// How many usable points it got.
        got: usize,
        /// How many it needs.
        need: usize,
    },
    /// The points do not span a plane (all coincident or collinear).
    #[error("{0}: degenerate geometry (points are coincident or collinear)")]
    Degenerate(&'static str),
    /// A parameter is out of its valid range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// Why it is invalid.
        reason: String,
    },
    /// A pixel box lies outside the cloud or is empty.
    #[error(
        "pixel box {x_min},{y_min}..{x_max},{y_max} does not intersect the {width}x{height} cloud"
    )]
    BoxOutsideCloud {
        /// Left edge (inclusive).
        x_min: i64,
        /// Top edge (inclusive).
        y_min: i64,
        /// Right edge (inclusive).
        x_max: i64,
        /// Bottom edge (inclusive).
        y_max: i64,
        /// Cloud width.
        width: usize,
        /// Cloud height.
        height: usize,
    },
    /// The cloud's buffers do not agree with its width and height.
    #[error("cloud shape mismatch: {0}")]
    Shape(String),
    /// The door normal, seen in odom, is (nearly) vertical, so no handle frame can be built.
    #[error("door normal is vertical in odom (z = {0:.3}); check the camera pose")]
    VerticalNormal(f64),
    /// Reading or writing a PCD file failed.
    #[error("PCD {path}: {reason}")]
    Pcd {
        /// The file.
        path: String,
        /// What failed.
        reason: String,
    },
    /// Loading or running the detector failed.
    #[error("detector: {0}")]
    Detector(String),
    /// A boxes / labels / model-card file could not be parsed.
    #[error("{path}:{line}: {reason}")]
    Parse {
        /// The file.
        path: String,
        /// 1-based line (0 when not line-oriented).
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// An I/O error with the file it concerns.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// Shorthand for results of this module.
pub type Result<T, E = PerceptionError> = std::result::Result<T, E>;

impl From<crate::robot::interface::cloud::CloudShapeError> for PerceptionError {
    fn from(e: crate::robot::interface::cloud::CloudShapeError) -> Self {
        PerceptionError::Shape(e.0)
    }
}

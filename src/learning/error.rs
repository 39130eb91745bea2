//! The typed errors of the learning module: bad input is reported, never
//! turned into a panic or a NaN result.

use thiserror::Error;

/// Why a trajectory could not be read, fitted or merged.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LearningError {
    /// A trajectory has fewer observations than the model's minimal sample.
    #[error("{model} needs at least {needed} observations, got {got}")]
    TooFewObservations {
        model: &'static str,
        needed: usize,
        got: usize,
    },
    /// An observation has a NaN or infinite coordinate.
    #[error("observation {index} is not finite")]
    NonFinite { index: usize },
    /// The observations do not determine the model (all equal, all collinear...).
    #[error("{model}: degenerate observations ({why})")]
    Degenerate {
        model: &'static str,
        why: &'static str,
    },
    /// A fitting parameter is out of its domain (σ ≤ 0, e_max ≤ σ, ...).
    #[error("invalid parameter {name}: {why}")]
    InvalidParameter {
        name: &'static str,
        why: &'static str,
    },
    /// A line of a trajectory file could not be parsed.
    #[error("line {line}: {why}")]
    Parse { line: usize, why: String },
}

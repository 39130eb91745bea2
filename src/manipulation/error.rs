//! Typed errors of the manipulation algorithms.

/// Why a manipulation computation could not be carried out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ManipulationError {
    /// A pose, bound or parameter is NaN or infinite.
    #[error("NonFinite: {0}")]
    NonFinite(String),
    /// A bound pair with `min > max`, or a rotation bound outside the RPY range.
    #[error("BadBounds: {0}")]
    BadBounds(String),
    /// A parameter outside its meaningful range (negative distance, zero steps, …).
    #[error("BadParameter: {0}")]
    BadParameter(String),
    /// An empty input (a chain without regions, a model without a direction, …).
    #[error("Empty: {0}")]
    Empty(String),
    /// The robot model or configuration was rejected.
    #[error("Model: {0}")]
    Model(String),
}

impl From<crate::robot::ModelError> for ManipulationError {
    fn from(e: crate::robot::ModelError) -> Self {
        Self::Model(e.to_string())
    }
}

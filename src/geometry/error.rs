//! Errors for geometric constructions from untrusted numbers.

/// Why a geometric value could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A NaN or infinite number was given.
    #[error("non-finite value in {what}")]
    NonFinite { what: &'static str },
    /// A direction of (near) zero length was given.
    #[error("degenerate (zero-length) direction in {what}")]
    ZeroDirection { what: &'static str },
    /// A 4x4 matrix whose upper-left block is not a rotation.
    #[error("matrix is not a rigid transform: {reason}")]
    NotRigid { reason: String },
}

//! Errors raised while loading a model or naming parts of it.

/// Why a model could not be loaded or a part of it could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read or is not well-formed URDF.
    #[error("cannot parse URDF: {0}")]
    Parse(String),
    /// The URDF has no links.
    #[error("URDF has no links")]
    Empty,
    /// Two links or two joints share a name.
    #[error("duplicate {kind} name `{name}`")]
    Duplicate { kind: &'static str, name: String },
    /// A name that is not in the model.
    #[error("no link named `{0}`")]
    MissingLink(String),
    /// A joint name that is not in the model.
    #[error("no joint named `{0}`")]
    MissingJoint(String),
    /// Zero or several links without a parent joint, or a link with two parents.
    #[error("links do not form a single tree: {0}")]
    NotATree(String),
    /// `base` is not an ancestor of `tip`, so no serial chain joins them.
    #[error("no chain from `{base}` down to `{tip}`: `{base}` is not an ancestor of `{tip}`")]
    NotConnected { base: String, tip: String },
    /// A joint type the model does not support (floating, planar, spherical).
    #[error("joint `{joint}` has unsupported type {kind}")]
    UnsupportedJoint { joint: String, kind: String },
    /// A malformed joint: zero axis, NaN origin, inverted limits, bad mimic.
    #[error("joint `{joint}`: {reason}")]
    BadJoint { joint: String, reason: String },
    /// A malformed collision or visual geometry.
    #[error("link `{link}`: {reason}")]
    BadGeometry { link: String, reason: String },
    /// A configuration vector of the wrong length or with non-finite values.
    #[error("configuration: {0}")]
    BadConfiguration(String),
}

//! Why a robot command or query failed.

/// A failed command or query. Backends map their own failures onto these kinds so skills can
/// react (retry on `GraspLost`, re-plan on `Unreachable`) without knowing the backend.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RobotError {
    /// The command did not finish within its deadline.
    #[error("{what} timed out after {seconds:.3} s")]
    Timeout { what: String, seconds: f64 },
    /// The controller refused the command (bad joint names, limits, malformed trajectory).
    #[error("controller rejected {what}: {reason}")]
    Rejected { what: String, reason: String },
    /// The gripper lost the object it was holding.
    #[error("grasp lost: {0}")]
    GraspLost(String),
    /// A frame name the robot does not know.
    #[error("unknown frame `{0}`")]
    UnknownFrame(String),
    /// A joint name the robot does not know.
    #[error("unknown joint `{0}`")]
    UnknownJoint(String),
    /// A sensor has no data (not started, or a frame could not be produced).
    #[error("sensor `{sensor}` unavailable: {reason}")]
    SensorUnavailable { sensor: String, reason: String },
    /// The backend itself failed (simulator error, a broken driver).
    #[error("backend failure: {0}")]
    Backend(String),
    /// The robot does not answer (a lost link); the call may succeed again later.
    #[error("robot disconnected: {0}")]
    Disconnected(String),
    /// The arm met something no plan expected and was stopped.
    #[error("unexpected contact: {0}")]
    Contact(String),
}

impl RobotError {
    /// Shorthand for a [`RobotError::Rejected`].
    pub fn rejected(what: impl Into<String>, reason: impl Into<String>) -> Self {
        RobotError::Rejected {
            what: what.into(),
            reason: reason.into(),
        }
    }
}

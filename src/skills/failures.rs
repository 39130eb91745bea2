//! Robot errors as tree failures: each kind gets the reason a tree can react to.

use crate::bt::Failure;
use crate::robot::interface::RobotError;

/// Failure reasons any skill that moves the robot may report, besides its own.
pub const ROBOT_FAILURES: [&str; 7] = [
    "GripperSlipped",
    "ControllerRejected",
    "Timeout",
    "SensorUnavailable",
    "RobotFailure",
    "Disconnected",
    "UnexpectedContact",
];

/// The failure a robot error becomes: a lost grasp is `GripperSlipped`, a refused or
/// aborted command `ControllerRejected`, and so on.
pub fn robot_failure(error: RobotError) -> Failure {
    let code = match &error {
        RobotError::GraspLost(_) => "GripperSlipped",
        RobotError::Rejected { .. } => "ControllerRejected",
        RobotError::Timeout { .. } => "Timeout",
        RobotError::SensorUnavailable { .. } => "SensorUnavailable",
        RobotError::Disconnected(_) => "Disconnected",
        RobotError::Contact(_) => "UnexpectedContact",
        RobotError::UnknownFrame(_) | RobotError::UnknownJoint(_) | RobotError::Backend(_) => {
            "RobotFailure"
        }
    };
    Failure::new(code, error.to_string())
}

/// A failure with a formatted message.
pub fn fail(code: &str, message: impl Into<String>) -> Failure {
    Failure::new(code.to_string(), message.into())
}

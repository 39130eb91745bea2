//! Node statuses and failure reasons.

use std::borrow::Cow;
use std::fmt;

use serde::{Deserialize, Serialize};

/// The status of a node, as in BehaviorTree.CPP v4.
///
/// `Idle` is the status of a node that has not been ticked since it was
/// created, halted or reset; a tick never returns it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    #[default]
    Idle,
    Running,
    Success,
    Failure,
    Skipped,
}

impl Status {
    /// `Success` or `Failure`: the node has finished.
    pub fn is_completed(self) -> bool {
        matches!(self, Status::Success | Status::Failure)
    }

    /// Lower-case name, as used in scenario files and traces.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Idle => "idle",
            Status::Running => "running",
            Status::Success => "success",
            Status::Failure => "failure",
            Status::Skipped => "skipped",
        }
    }

    /// Parses the lower-case name (also accepts BehaviorTree.CPP's upper case).
    pub fn parse(text: &str) -> Option<Status> {
        match text.to_ascii_lowercase().as_str() {
            "idle" => Some(Status::Idle),
            "running" => Some(Status::Running),
            "success" => Some(Status::Success),
            "failure" => Some(Status::Failure),
            "skipped" => Some(Status::Skipped),
            _ => None,
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Why a node failed: a short code trees can branch on (`GripperSlipped`,
/// `IkUnreachable`, ...) and a message for people.
///
/// Both are `Cow<'static, str>`: a code or message written as a literal is never copied, so
/// a tree whose leaves fail every tick (a Fallback trying its options) allocates nothing to
/// pass the reason up, keep it, and write it to the blackboard.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Failure {
    pub code: Cow<'static, str>,
    pub message: Cow<'static, str>,
}

impl Failure {
    pub fn new(code: impl Into<Cow<'static, str>>, message: impl Into<Cow<'static, str>>) -> Self {
        Failure {
            code: code.into(),
            message: message.into(),
        }
    }

    /// A failure with only a code; the message repeats it.
    pub fn code(code: impl Into<Cow<'static, str>>) -> Self {
        let code = code.into();
        Failure {
            message: code.clone(),
            code,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.message.is_empty() || self.message == self.code {
            f.write_str(&self.code)
        } else {
            write!(f, "{}: {}", self.code, self.message)
        }
    }
}

impl std::error::Error for Failure {}

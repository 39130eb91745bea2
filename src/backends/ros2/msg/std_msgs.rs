//! `std_msgs`: Header.

use serde::{Deserialize, Serialize};

use super::builtin::Time;
use super::ros_message;

/// `std_msgs/Header`: time stamp and frame.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    pub stamp: Time,
    pub frame_id: String,
}
ros_message!(Header, "std_msgs", "Header");

impl Header {
    pub fn new(stamp: f64, frame_id: impl Into<String>) -> Self {
        Header {
            stamp: Time::from_seconds(stamp),
            frame_id: frame_id.into(),
        }
    }
}

//! `tf2_msgs`: TFMessage (on `/tf` and `/tf_static`).

use serde::{Deserialize, Serialize};

use super::geometry::TransformStamped;
use super::ros_message;

/// `tf2_msgs/TFMessage`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TfMessage {
    pub transforms: Vec<TransformStamped>,
}
ros_message!(TfMessage, "tf2_msgs", "TFMessage");

//! `nav_msgs`: Odometry.

use serde::{Deserialize, Serialize};

use super::geometry::{PoseWithCovariance, TwistWithCovariance};
use super::ros_message;
use super::std_msgs::Header;

/// `nav_msgs/Odometry`: `child_frame_id` (the base) in `header.frame_id` (odom).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Odometry {
    pub header: Header,
    pub child_frame_id: String,
    pub pose: PoseWithCovariance,
    pub twist: TwistWithCovariance,
}
ros_message!(Odometry, "nav_msgs", "Odometry");

//! The ROS frame names of the HSR that the interface speaks in.

/// The odometry frame: the fixed world frame of the interface.
pub const ODOM: &str = "odom";
/// The robot's footprint on the floor.
pub const BASE_FOOTPRINT: &str = "base_footprint";
/// The palm frame; grasps and compliance stiffness are expressed in it (z points out of the palm).
pub const HAND_PALM: &str = "hand_palm_link";
/// The wrist force/torque sensor frame wrenches are reported in.
pub const WRIST_FT_SENSOR: &str = "wrist_ft_sensor_frame";
/// The head RGB-D camera's optical frame (z forward, x right, y down); clouds are in it.
pub const HEAD_RGBD_SENSOR_RGB: &str = "head_rgbd_sensor_rgb_frame";

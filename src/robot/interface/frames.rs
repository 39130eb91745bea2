//! The one list of HSR frame names (ROS TF frames and URDF links) the crate speaks in;
//! everything in `src/` names a frame through these constants.

/// The odometry frame: the fixed world frame of the interface and the root of
/// `urdf/hsrb.urdf` (in front of the virtual base joints).
pub const ODOM: &str = "odom";
/// The robot's footprint on the floor.
pub const BASE_FOOTPRINT: &str = "base_footprint";
/// The palm frame; grasps and compliance stiffness are expressed in it (z points out of the palm).
pub const HAND_PALM: &str = "hand_palm_link";
/// The wrist force/torque sensor frame wrenches are reported in.
pub const WRIST_FT_SENSOR: &str = "wrist_ft_sensor_frame";
/// The head RGB-D camera's optical frame (z forward, x right, y down); clouds are in it.
pub const HEAD_RGBD_SENSOR_RGB: &str = "head_rgbd_sensor_rgb_frame";
/// The head RGB-D camera's URDF link, which the simulator's model places the optical
/// frame [`HEAD_RGBD_SENSOR_RGB`] at.
pub const HEAD_RGBD_SENSOR_LINK: &str = "head_rgbd_sensor_link";

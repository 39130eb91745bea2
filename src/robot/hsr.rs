//! Names the Toyota HSR-B uses for its frames and its whole-body chain.

/// Root of `urdf/hsrb.urdf`: the odometry frame in front of the virtual base joints.
pub const ODOM_FRAME: &str = "odom";
/// The robot's footprint frame on the floor.
pub const BASE_FOOTPRINT: &str = "base_footprint";
/// The palm frame grasps are expressed in.
pub const HAND_PALM: &str = "hand_palm_link";
/// The head RGB-D camera's optical frame.
pub const HEAD_RGBD_SENSOR: &str = "head_rgbd_sensor_link";
/// The wrist force/torque sensor frame.
pub const WRIST_FT_SENSOR: &str = "wrist_ft_sensor_frame";

/// Virtual planar base joints (x, y, yaw) as the omni-base controller names them.
pub const BASE_JOINTS: [&str; 3] = ["odom_x", "odom_y", "odom_t"];
/// The arm joints of the whole-body chain (torso_lift_joint follows arm_lift_joint).
pub const ARM_JOINTS: [&str; 5] = [
    "arm_lift_joint",
    "arm_flex_joint",
    "arm_roll_joint",
    "wrist_flex_joint",
    "wrist_roll_joint",
];
/// The whole-body chain in order: base joints then arm joints.
pub const WHOLE_BODY_JOINTS: [&str; 8] = [
    "odom_x",
    "odom_y",
    "odom_t",
    "arm_lift_joint",
    "arm_flex_joint",
    "arm_roll_joint",
    "wrist_flex_joint",
    "wrist_roll_joint",
];
/// The gripper's driven joint.
pub const HAND_MOTOR_JOINT: &str = "hand_motor_joint";
/// Head joints that point the camera.
pub const HEAD_JOINTS: [&str; 2] = ["head_pan_joint", "head_tilt_joint"];

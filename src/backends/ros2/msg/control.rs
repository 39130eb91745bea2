//! `control_msgs/action/FollowJointTrajectory` (as in ROS 2 Humble and later) and the HSR's
//! gripper action `tmc_control_msgs/action/GripperApplyEffort`.

use serde::{Deserialize, Serialize};

use super::builtin::Duration;
use super::ros_message;
use super::std_msgs::Header;
use super::trajectory::{
    JointTrajectory, JointTrajectoryPoint, MultiDofJointTrajectory, MultiDofJointTrajectoryPoint,
};

/// `control_msgs/JointTolerance`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointTolerance {
    pub name: String,
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}
ros_message!(JointTolerance, "control_msgs", "JointTolerance");

/// `control_msgs/JointComponentTolerance`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointComponentTolerance {
    pub joint_name: String,
    pub component: u16,
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}
ros_message!(
    JointComponentTolerance,
    "control_msgs",
    "JointComponentTolerance"
);

/// The goal of `FollowJointTrajectory`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowJointTrajectoryGoal {
    pub trajectory: JointTrajectory,
    pub multi_dof_trajectory: MultiDofJointTrajectory,
    pub path_tolerance: Vec<JointTolerance>,
    pub component_path_tolerance: Vec<JointComponentTolerance>,
    pub goal_tolerance: Vec<JointTolerance>,
    pub component_goal_tolerance: Vec<JointComponentTolerance>,
    pub goal_time_tolerance: Duration,
}
ros_message!(
    FollowJointTrajectoryGoal,
    "control_msgs",
    "FollowJointTrajectory_Goal"
);

/// The result of `FollowJointTrajectory` (`error_code` 0 is success).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowJointTrajectoryResult {
    pub error_code: i32,
    pub error_string: String,
}
ros_message!(
    FollowJointTrajectoryResult,
    "control_msgs",
    "FollowJointTrajectory_Result"
);

impl FollowJointTrajectoryResult {
    pub const SUCCESSFUL: i32 = 0;
    pub const INVALID_GOAL: i32 = -1;
    pub const INVALID_JOINTS: i32 = -2;
    pub const OLD_HEADER_TIMESTAMP: i32 = -3;
    pub const PATH_TOLERANCE_VIOLATED: i32 = -4;
    pub const GOAL_TOLERANCE_VIOLATED: i32 = -5;
}

/// The feedback of `FollowJointTrajectory`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FollowJointTrajectoryFeedback {
    pub header: Header,
    pub joint_names: Vec<String>,
    pub desired: JointTrajectoryPoint,
    pub actual: JointTrajectoryPoint,
    pub error: JointTrajectoryPoint,
    pub multi_dof_joint_names: Vec<String>,
    pub multi_dof_desired: MultiDofJointTrajectoryPoint,
    pub multi_dof_actual: MultiDofJointTrajectoryPoint,
    pub multi_dof_error: MultiDofJointTrajectoryPoint,
}
ros_message!(
    FollowJointTrajectoryFeedback,
    "control_msgs",
    "FollowJointTrajectory_Feedback"
);

/// The goal of the HSR gripper's `GripperApplyEffort` (`effort` in N·m of the hand motor,
/// negative closes).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GripperApplyEffortGoal {
    pub effort: f64,
    pub do_control_stop: bool,
}
ros_message!(
    GripperApplyEffortGoal,
    "tmc_control_msgs",
    "GripperApplyEffort_Goal"
);

/// Result (and feedback) of `GripperApplyEffort`: `stalled` means the fingers stopped on an
/// object before closing fully.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GripperApplyEffortResult {
    pub effort: f64,
    pub stalled: bool,
    pub reached_goal: bool,
}
ros_message!(
    GripperApplyEffortResult,
    "tmc_control_msgs",
    "GripperApplyEffort_Result"
);

//! Names the Toyota HSR-B uses for its joints and its whole-body chain; its frame names are
//! in [`crate::robot::interface::frames`].

use crate::robot::interface::frames;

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

/// Link pairs whose primitive shapes overlap although the real shells are shaped to clear
/// (the head tilting over the torso top) or are meant to touch (the fingers closing).
pub const ALLOWED_SELF_COLLISIONS: [(&str, &str); 5] = [
    ("torso_lift_link", "head_tilt_link"),
    ("hand_l_distal_link", "hand_r_distal_link"),
    ("hand_l_spring_proximal_link", "hand_r_spring_proximal_link"),
    ("hand_l_spring_proximal_link", "hand_r_distal_link"),
    ("hand_r_spring_proximal_link", "hand_l_distal_link"),
];

/// The HSR's transport pose: lift down, arm up, wrist folded (joint name, value).
pub const FOLDED_ARM: [(&str, f64); 5] = [
    ("arm_lift_joint", 0.0),
    ("arm_flex_joint", 0.0),
    ("arm_roll_joint", -std::f64::consts::FRAC_PI_2),
    ("wrist_flex_joint", -std::f64::consts::FRAC_PI_2),
    ("wrist_roll_joint", 0.0),
];

/// The collision model of an HSR with [`ALLOWED_SELF_COLLISIONS`] excluded.
pub fn collision_model(
    model: &super::RobotModel,
) -> Result<super::collision::CollisionModel, super::ModelError> {
    let mut collision = super::collision::CollisionModel::new(model);
    for (a, b) in ALLOWED_SELF_COLLISIONS {
        collision.allow_pair(model, a, b)?;
    }
    Ok(collision)
}

/// A full configuration of `model` in the [`FOLDED_ARM`] pose, everything else neutral.
pub fn folded_configuration(model: &super::RobotModel) -> Result<Vec<f64>, super::ModelError> {
    let mut q = model.neutral_configuration();
    for (name, value) in FOLDED_ARM {
        q[model.variable_id(name)?] = value;
    }
    Ok(q)
}

/// Mobility weight of the base joints once the solver unlocks them.
pub const BASE_WEIGHT: f64 = 0.25;
/// IK attempts made with the base locked before the base may move.
pub const ARM_ONLY_ATTEMPTS: usize = 4;

/// The whole-body IK solver `odom → hand_palm_link`: the base moves only when the arm alone
/// cannot reach, and then with [`BASE_WEIGHT`].
pub fn whole_body_ik(model: &super::RobotModel) -> Result<super::ik::IkSolver, WholeBodyError> {
    let chain = super::KinematicChain::new(model, frames::ODOM, frames::HAND_PALM)?;
    let options =
        super::ik::IkOptions::whole_body(&chain, &BASE_JOINTS, BASE_WEIGHT, ARM_ONLY_ATTEMPTS);
    Ok(super::ik::IkSolver::new(chain, options)?)
}

/// Why the whole-body solver could not be built.
#[derive(Debug, thiserror::Error)]
pub enum WholeBodyError {
    #[error(transparent)]
    Model(#[from] super::ModelError),
    #[error(transparent)]
    Ik(#[from] super::ik::IkError),
}

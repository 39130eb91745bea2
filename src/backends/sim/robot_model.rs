//! The simulated robot's kinematic model: the HSR URDF, the links the interface names, and
//! the joint velocity limits (read from the same URDF, which `RobotModel` does not keep).

use std::collections::HashMap;

use crate::robot::interface::frames;
use crate::robot::{hsr, RobotModel};

/// The HSR model the simulator embeds, so it runs without any files.
pub const HSR_URDF: &str = include_str!("../../../urdf/hsrb.urdf");

/// Fallback velocity limit for joints whose URDF gives none (rad/s or m/s).
const DEFAULT_VELOCITY_LIMIT: f64 = 1.0;

/// The kinematic model with the indices the simulator needs every step.
#[derive(Debug, Clone)]
pub struct SimRobotModel {
    pub model: RobotModel,
    /// Velocity limit of each model variable.
    pub velocity_limits: Vec<f64>,
    pub hand_link: usize,
    pub wrist_sensor_link: usize,
    pub camera_link: usize,
    pub base_link: usize,
    /// Model variable indices of `odom_x`, `odom_y`, `odom_t`.
    pub base_variables: [usize; 3],
    pub hand_motor_variable: usize,
    pub head_variables: [usize; 2],
}

impl SimRobotModel {
    /// Loads the embedded HSR model.
    pub fn hsr() -> Result<Self, String> {
        let model = RobotModel::from_urdf_str(HSR_URDF).map_err(|e| e.to_string())?;
        let parsed = urdf_rs::read_from_string(HSR_URDF).map_err(|e| e.to_string())?;
        let limits: HashMap<&str, f64> = parsed
            .joints
            .iter()
            .map(|j| (j.name.as_str(), j.limit.velocity))
            .collect();
        let velocity_limits = model
            .variables
            .iter()
            .map(|v| match limits.get(v.name.as_str()) {
                Some(&l) if l > 0.0 && l.is_finite() => l,
                _ => DEFAULT_VELOCITY_LIMIT,
            })
            .collect();
        let link = |name: &str| model.link_id(name).map_err(|e| e.to_string());
        let var = |name: &str| model.variable_id(name).map_err(|e| e.to_string());
        Ok(SimRobotModel {
            hand_link: link(frames::HAND_PALM)?,
            wrist_sensor_link: link(frames::WRIST_FT_SENSOR)?,
            camera_link: link(frames::HEAD_RGBD_SENSOR_LINK)?,
            base_link: link(frames::BASE_FOOTPRINT)?,
            base_variables: [
                var(hsr::BASE_JOINTS[0])?,
                var(hsr::BASE_JOINTS[1])?,
                var(hsr::BASE_JOINTS[2])?,
            ],
            hand_motor_variable: var(hsr::HAND_MOTOR_JOINT)?,
            head_variables: [var(hsr::HEAD_JOINTS[0])?, var(hsr::HEAD_JOINTS[1])?],
            velocity_limits,
            model,
        })
    }

    /// The model link behind an interface frame name (the interface's camera optical frame
    /// is the model's `head_rgbd_sensor_link`; every model link name is accepted as is).
    pub fn link_for_frame(&self, frame: &str) -> Option<usize> {
        let name = if frame == frames::HEAD_RGBD_SENSOR_RGB {
            frames::HEAD_RGBD_SENSOR_LINK
        } else {
            frame
        };
        self.model.link_id(name).ok()
    }
}

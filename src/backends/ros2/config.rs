//! `config/hsr_ros2.yaml`: the ROS 2 names, per-topic max ages and timeouts of the HSR
//! backend and the mission-layer action server.

use std::path::Path;

use serde::Deserialize;

/// The topic names the backend subscribes and publishes.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Topics {
    pub joint_states: String,
    pub odometry: String,
    pub cmd_vel: String,
    pub wrist_wrench: String,
    pub cloud: String,
    pub image: String,
    pub camera_info: String,
    pub tf: String,
    pub tf_static: String,
    pub clock: String,
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            joint_states: "/joint_states".into(),
            odometry: "/omni_base_controller/odom".into(),
            cmd_vel: "/omni_base_controller/cmd_vel".into(),
            wrist_wrench: "/wrist_wrench/raw".into(),
            cloud: "/head_rgbd_sensor/depth_registered/rectified_points".into(),
            image: "/head_rgbd_sensor/rgb/image_rect_color".into(),
            camera_info: "/head_rgbd_sensor/rgb/camera_info".into(),
            tf: "/tf".into(),
            tf_static: "/tf_static".into(),
            clock: "/clock".into(),
        }
    }
}

/// The action names (and the grasp action's type).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Actions {
    pub arm: String,
    pub head: String,
    pub base: String,
    pub gripper: String,
    pub grasp: String,
    /// `package/Name` of the grasp action.
    pub grasp_type: String,
}

impl Default for Actions {
    fn default() -> Self {
        Actions {
            arm: "/arm_trajectory_controller/follow_joint_trajectory".into(),
            head: "/head_trajectory_controller/follow_joint_trajectory".into(),
            base: "/omni_base_controller/follow_joint_trajectory".into(),
            gripper: "/gripper_controller/follow_joint_trajectory".into(),
            grasp: "/gripper_controller/grasp".into(),
            grasp_type: "tmc_control_msgs/GripperApplyEffort".into(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Services {
    pub compliance: String,
}

impl Default for Services {
    fn default() -> Self {
        Services {
            compliance: "/jamb/set_compliance".into(),
        }
    }
}

/// Which joints each controller drives.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Joints {
    pub arm: Vec<String>,
    pub head: Vec<String>,
    pub base: Vec<String>,
    pub hand: String,
}

impl Default for Joints {
    fn default() -> Self {
        let s = |v: &[&str]| v.iter().map(|s| s.to_string()).collect();
        Joints {
            arm: s(&[
                "arm_lift_joint",
                "arm_flex_joint",
                "arm_roll_joint",
                "wrist_flex_joint",
                "wrist_roll_joint",
            ]),
            head: s(&["head_pan_joint", "head_tilt_joint"]),
            base: s(&["odom_x", "odom_y", "odom_t"]),
            hand: "hand_motor_joint".into(),
        }
    }
}

/// Seconds (wall clock) after which a topic's latest message is stale.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MaxAge {
    pub joint_states: f64,
    pub odometry: f64,
    pub wrist_wrench: f64,
    pub cloud: f64,
    pub tf: f64,
    pub clock: f64,
}

impl Default for MaxAge {
    fn default() -> Self {
        MaxAge {
            joint_states: 1.0,
            odometry: 1.0,
            wrist_wrench: 1.0,
            cloud: 5.0,
            tf: 1.0,
            clock: 2.0,
        }
    }
}

/// Seconds before a call gives up.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Timeouts {
    pub discovery: f64,
    pub response: f64,
    pub motion_margin: f64,
    pub gripper: f64,
    pub capture: f64,
}

impl Default for Timeouts {
    fn default() -> Self {
        Timeouts {
            discovery: 15.0,
            response: 5.0,
            motion_margin: 10.0,
            gripper: 10.0,
            capture: 10.0,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GripperConfig {
    /// Hand motor angle of the open hand (rad).
    pub open_position: f64,
    /// Hand motor angle of the fully closed hand (rad).
    pub closed_position: f64,
    /// Fingertip opening at `open_position` (m); the opening is linear in the angle.
    pub open_width: f64,
    /// Grasp effort per newton of grip force (negative closes).
    pub effort_per_newton: f64,
    /// Seconds the opening motion takes.
    pub open_seconds: f64,
    /// Fingertip opening (m) at or below which the fingers have closed on nothing: a
    /// handle that slips out lets them close fully, so a grasp reads as lost once the
    /// opening falls this low, whichever motion (or none) was running when it slipped.
    pub empty_width: f64,
}

impl Default for GripperConfig {
    fn default() -> Self {
        GripperConfig {
            open_position: 1.2,
            closed_position: -0.798,
            open_width: 0.132,
            effort_per_newton: -0.01,
            open_seconds: 1.0,
            empty_width: 0.005,
        }
    }
}

impl GripperConfig {
    /// Whether the fingers at hand motor angle `q` have closed on nothing.
    pub fn empty_at(&self, q: f64) -> bool {
        self.width_at(q) <= self.empty_width
    }

    /// Fingertip opening (m) at hand motor angle `q`, linear between closed and open.
    pub fn width_at(&self, q: f64) -> f64 {
        let span = self.open_position - self.closed_position;
        if span.abs() < 1e-9 || !q.is_finite() {
            return 0.0;
        }
        (self.open_width * (q - self.closed_position) / span).max(0.0)
    }
}

/// Speeds used to time simple motions, and the start delay of multi-controller motions.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotionConfig {
    /// m/s for base goals.
    pub base_linear_speed: f64,
    /// rad/s for base goals.
    pub base_angular_speed: f64,
    /// rad/s for head goals.
    pub head_speed: f64,
    /// Seconds ahead (robot clock) a motion split over several controllers is stamped to
    /// start, so that they all start together.
    pub start_delay: f64,
    /// Period (s) of `cmd_vel` messages while driving.
    pub cmd_vel_period: f64,
}

impl Default for MotionConfig {
    fn default() -> Self {
        MotionConfig {
            base_linear_speed: 0.2,
            base_angular_speed: 0.5,
            head_speed: 1.0,
            start_delay: 0.1,
            cmd_vel_period: 0.1,
        }
    }
}

/// What a goal arriving while another runs does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BusyPolicy {
    /// The new goal is refused with a reason; the running one carries on.
    Reject,
    /// The running goal is cancelled (tree halted, robot stopped) and the new one starts.
    Preempt,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunTreeConfig {
    pub action: String,
    pub feedback_hz: f64,
    pub busy: BusyPolicy,
}

impl Default for RunTreeConfig {
    fn default() -> Self {
        RunTreeConfig {
            action: "/jamb/run_tree".into(),
            feedback_hz: 5.0,
            busy: BusyPolicy::Reject,
        }
    }
}

/// How services and actions put their request ids on the wire: as ROS 2 with Fast DDS
/// (and RTI Connext) does, or as ROS 2 with Cyclone DDS does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ServiceMappingChoice {
    Enhanced,
    Cyclone,
}

impl ServiceMappingChoice {
    pub fn mapping(self) -> ros2_client::ServiceMapping {
        match self {
            ServiceMappingChoice::Enhanced => ros2_client::ServiceMapping::Enhanced,
            ServiceMappingChoice::Cyclone => ros2_client::ServiceMapping::Cyclone,
        }
    }
}

/// The whole ROS 2 configuration.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Ros2Config {
    pub domain_id: u16,
    pub localhost_only: bool,
    pub use_sim_time: bool,
    pub service_mapping: ServiceMappingChoice,
    pub node_name: String,
    pub namespace: String,
    pub topics: Topics,
    pub actions: Actions,
    pub services: Services,
    pub joints: Joints,
    pub max_age: MaxAge,
    pub timeouts: Timeouts,
    pub gripper: GripperConfig,
    pub motion: MotionConfig,
    pub run_tree: RunTreeConfig,
}

impl Default for Ros2Config {
    fn default() -> Self {
        Ros2Config {
            domain_id: 0,
            localhost_only: false,
            use_sim_time: false,
            service_mapping: ServiceMappingChoice::Enhanced,
            node_name: "jamb".into(),
            namespace: "/".into(),
            topics: Topics::default(),
            actions: Actions::default(),
            services: Services::default(),
            joints: Joints::default(),
            max_age: MaxAge::default(),
            timeouts: Timeouts::default(),
            gripper: GripperConfig::default(),
            motion: MotionConfig::default(),
            run_tree: RunTreeConfig::default(),
        }
    }
}

/// Why the configuration is unusable.
#[derive(Debug, thiserror::Error)]
pub enum Ros2ConfigError {
    #[error("{path}: {message}")]
    Read { path: String, message: String },
    #[error("{0}")]
    Invalid(String),
}

impl Ros2Config {
    /// Reads a file, then applies `ROS_DOMAIN_ID` and `ROS_LOCALHOST_ONLY=1`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, Ros2ConfigError> {
        let path = path.as_ref();
        let read = |message: String| Ros2ConfigError::Read {
            path: path.display().to_string(),
            message,
        };
        let text = crate::files::read_to_string(path).map_err(|e| read(e.to_string()))?;
        let mut config: Ros2Config =
            serde_saphyr::from_str(&text).map_err(|e| read(e.to_string()))?;
        config.apply_environment()?;
        config.validate()?;
        Ok(config)
    }

    /// `ROS_DOMAIN_ID` and `ROS_LOCALHOST_ONLY=1` override the file, as in ROS 2.
    pub fn apply_environment(&mut self) -> Result<(), Ros2ConfigError> {
        if let Ok(id) = std::env::var("ROS_DOMAIN_ID") {
            self.domain_id = id
                .trim()
                .parse()
                .map_err(|_| Ros2ConfigError::Invalid(format!("ROS_DOMAIN_ID={id}")))?;
        }
        if std::env::var("ROS_LOCALHOST_ONLY").is_ok_and(|v| v.trim() == "1") {
            self.localhost_only = true;
        }
        Ok(())
    }

    /// Checks the numbers (positive ages and timeouts, domain id in DDS's range).
    pub fn validate(&self) -> Result<(), Ros2ConfigError> {
        let bad = |what: &str| Err(Ros2ConfigError::Invalid(format!("{what} must be positive")));
        let m = &self.max_age;
        for (name, v) in [
            ("max_age.joint_states", m.joint_states),
            ("max_age.odometry", m.odometry),
            ("max_age.wrist_wrench", m.wrist_wrench),
            ("max_age.cloud", m.cloud),
            ("max_age.tf", m.tf),
            ("max_age.clock", m.clock),
            ("timeouts.discovery", self.timeouts.discovery),
            ("timeouts.response", self.timeouts.response),
            ("timeouts.motion_margin", self.timeouts.motion_margin),
            ("timeouts.gripper", self.timeouts.gripper),
            ("timeouts.capture", self.timeouts.capture),
            ("run_tree.feedback_hz", self.run_tree.feedback_hz),
            ("gripper.open_seconds", self.gripper.open_seconds),
            ("gripper.empty_width", self.gripper.empty_width),
            ("motion.base_linear_speed", self.motion.base_linear_speed),
            ("motion.base_angular_speed", self.motion.base_angular_speed),
            ("motion.head_speed", self.motion.head_speed),
            ("motion.cmd_vel_period", self.motion.cmd_vel_period),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name);
            }
        }
        if self.domain_id > 232 {
            return Err(Ros2ConfigError::Invalid(format!(
                "domain_id {} is outside 0..=232",
                self.domain_id
            )));
        }
        if self.joints.base.len() != 3 {
            return Err(Ros2ConfigError::Invalid(
                "joints.base needs the three planar joints (x, y, yaw)".into(),
            ));
        }
        if self.actions.grasp_type.split('/').count() != 2 {
            return Err(Ros2ConfigError::Invalid(
                "actions.grasp_type must be package/Name".into(),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_reads_as_the_defaults() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/config/hsr_ros2.yaml");
        let text = std::fs::read_to_string(path).unwrap();
        let config: Ros2Config = serde_saphyr::from_str(&text).unwrap();
        assert_eq!(config, Ros2Config::default());
        config.validate().unwrap();
    }

    #[test]
    fn fingers_closed_past_the_empty_width_hold_nothing() {
        let g = GripperConfig::default();
        assert!(g.empty_at(g.closed_position));
        assert!(g.empty_at(g.closed_position - 0.1), "past the stop");
        // Fingers stalled on a 3 cm handle hold it.
        let on_handle =
            g.closed_position + 0.03 / g.open_width * (g.open_position - g.closed_position);
        assert!(!g.empty_at(on_handle));
        assert!(!g.empty_at(g.open_position));
        assert!(g.empty_at(f64::NAN), "an unreadable hand holds nothing");
    }

    #[test]
    fn bad_numbers_and_unknown_keys_are_refused() {
        let mut c = Ros2Config::default();
        c.max_age.cloud = 0.0;
        assert!(c
            .validate()
            .unwrap_err()
            .to_string()
            .contains("max_age.cloud"));
        assert!(serde_saphyr::from_str::<Ros2Config>("topicz: {}").is_err());
    }
}

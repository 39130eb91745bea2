//! Plain data exchanged through the robot interface, in ROS units.

use nalgebra::{Isometry3, Vector3};

use super::OrganizedCloud;

/// Joint positions (rad or m) and velocities by name, at a time stamp (s, robot clock).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointState {
    pub stamp: f64,
    pub names: Vec<String>,
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
}

impl JointState {
    /// The position of a joint by name.
    pub fn position(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.positions[i])
    }

    /// The velocities of `names`, in that order; an unreported joint is
    /// [`RobotError::UnknownJoint`](super::RobotError::UnknownJoint).
    pub fn velocities_of(&self, names: &[String]) -> Result<Vec<f64>, super::RobotError> {
        names
            .iter()
            .map(|n| {
                self.names
                    .iter()
                    .position(|m| m == n)
                    .and_then(|i| self.velocities.get(i).copied())
                    .ok_or_else(|| super::RobotError::UnknownJoint(n.clone()))
            })
            .collect()
    }

    /// The positions of `names`, in that order; an unreported joint is
    /// [`RobotError::UnknownJoint`](super::RobotError::UnknownJoint).
    pub fn positions_of(&self, names: &[String]) -> Result<Vec<f64>, super::RobotError> {
        names
            .iter()
            .map(|n| {
                self.position(n)
                    .ok_or_else(|| super::RobotError::UnknownJoint(n.clone()))
            })
            .collect()
    }
}

/// One waypoint of a joint trajectory: positions reached `time_from_start` seconds after the
/// trajectory starts.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPoint {
    pub positions: Vec<f64>,
    pub time_from_start: f64,
}

/// A joint trajectory as `trajectory_msgs/JointTrajectory`: joint names and waypoints with
/// strictly increasing times. Whole-body trajectories may include the base joints
/// `odom_x`, `odom_y`, `odom_t`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointTrajectory {
    pub joint_names: Vec<String>,
    pub points: Vec<TrajectoryPoint>,
}

impl JointTrajectory {
    /// Checks the shape: names present and unique, every point sized to the names, finite,
    /// times positive and strictly increasing.
    pub fn validate(&self) -> Result<(), String> {
        if self.joint_names.is_empty() {
            return Err("no joint names".into());
        }
        if self.points.is_empty() {
            return Err("no points".into());
        }
        for (i, n) in self.joint_names.iter().enumerate() {
            if self.joint_names[..i].contains(n) {
                return Err(format!("joint `{n}` listed twice"));
            }
        }
        let mut last = 0.0;
        for (i, p) in self.points.iter().enumerate() {
            if p.positions.len() != self.joint_names.len() {
                return Err(format!(
                    "point {i} has {} positions for {} joints",
                    p.positions.len(),
                    self.joint_names.len()
                ));
            }
            if !p.positions.iter().all(|v| v.is_finite()) || !p.time_from_start.is_finite() {
                return Err(format!("point {i} is not finite"));
            }
            if p.time_from_start <= last && !(i == 0 && p.time_from_start == 0.0) {
                return Err(format!("point {i}: times must increase strictly"));
            }
            last = p.time_from_start;
        }
        Ok(())
    }

    /// Duration of the trajectory (time of its last point).
    pub fn duration(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.time_from_start)
    }
}

/// A planar base velocity in `base_footprint`: m/s forward and left, rad/s about z.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseVelocity {
    pub vx: f64,
    pub vy: f64,
    pub wz: f64,
}

impl BaseVelocity {
    /// Checks a command to drive at this velocity for `seconds`: every value finite
    /// and the duration not negative. Every backend refuses the same commands.
    pub fn check_command(&self, seconds: f64) -> Result<(), super::RobotError> {
        if [self.vx, self.vy, self.wz, seconds]
            .iter()
            .all(|v| v.is_finite())
            && seconds >= 0.0
        {
            Ok(())
        } else {
            Err(super::RobotError::rejected(
                "base velocity",
                "needs finite values and a non-negative duration",
            ))
        }
    }
}

/// A force (N) and torque (N·m) in a named frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrench {
    pub force: Vector3<f64>,
    pub torque: Vector3<f64>,
}

impl Wrench {
    /// The zero wrench.
    pub fn zero() -> Self {
        Wrench {
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
        }
    }
}

/// Impedance control of the hand: per-axis stiffness in `hand_palm_link`, N/m for the
/// translations and N·m/rad for the rotations. Lower stiffness lets the hand yield to a
/// constraint (a door's hinge) instead of fighting it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliance {
    pub linear: Vector3<f64>,
    pub angular: Vector3<f64>,
}

impl Compliance {
    /// Checks that every stiffness is finite and positive.
    pub fn validate(&self) -> Result<(), String> {
        if self
            .linear
            .iter()
            .chain(self.angular.iter())
            .all(|k| k.is_finite() && *k > 0.0)
        {
            Ok(())
        } else {
            Err("stiffness must be finite and positive".into())
        }
    }
}

/// The gripper's opening (m between the fingertips) and whether it holds an object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperState {
    pub width: f64,
    pub holding: bool,
}

/// One head camera frame: the organized cloud (points in the optical frame, colours aligned),
/// its time stamp (s) and the optical frame's name.
#[derive(Debug, Clone, PartialEq)]
pub struct CameraFrame {
    pub stamp: f64,
    pub frame_id: String,
    pub cloud: OrganizedCloud,
}

impl CameraFrame {
    /// The camera pose in `odom`.
    pub fn camera_pose(&self) -> Isometry3<f64> {
        self.cloud.sensor_pose
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn trajectory(times: &[f64]) -> JointTrajectory {
        JointTrajectory {
            joint_names: vec!["a".into(), "b".into()],
            points: times
                .iter()
                .map(|&t| TrajectoryPoint {
                    positions: vec![0.0, 1.0],
                    time_from_start: t,
                })
                .collect(),
        }
    }

    #[test]
    fn trajectory_shape_is_checked() {
        assert!(trajectory(&[0.5, 1.0]).validate().is_ok());
        assert!(
            trajectory(&[0.0, 1.0]).validate().is_ok(),
            "a start point at t = 0 is allowed"
        );
        assert!(trajectory(&[]).validate().is_err());
        assert!(trajectory(&[1.0, 1.0]).validate().is_err());
        assert!(trajectory(&[-1.0]).validate().is_err());
        let mut t = trajectory(&[1.0]);
        t.points[0].positions.pop();
        assert!(t
            .validate()
            .unwrap_err()
            .contains("1 positions for 2 joints"));
        let mut t = trajectory(&[1.0]);
        t.joint_names[1] = "a".into();
        assert!(t.validate().unwrap_err().contains("twice"));
        assert_eq!(trajectory(&[0.5, 2.0]).duration(), 2.0);
    }

    #[test]
    fn stiffness_must_be_positive() {
        let ok = Compliance {
            linear: Vector3::repeat(300.0),
            angular: Vector3::repeat(10.0),
        };
        assert!(ok.validate().is_ok());
        let mut bad = ok;
        bad.angular.z = 0.0;
        assert!(bad.validate().is_err());
        bad.angular.z = f64::NAN;
        assert!(bad.validate().is_err());
    }

    #[test]
    fn joint_state_lookup_by_name() {
        let s = JointState {
            stamp: 0.0,
            names: vec!["x".into(), "y".into()],
            positions: vec![1.0, 2.0],
            velocities: vec![0.0, 0.0],
        };
        assert_eq!(s.position("y"), Some(2.0));
        assert_eq!(s.position("z"), None);
    }
}

//! Unlatching a grasped handle without knowing its mechanism, "if it moves, it works"
//! (thesis 5.2.2): turn the wrist one way by a target angle in small position steps while
//! watching the torque about the palm's z axis; past the threshold, turn back and try the
//! other way. Success if a direction turns the full angle under the threshold, or if neither
//! turns (a fixed handle, which is simply pulled). Then a short compliant pull confirms the
//! door is free: the handle must move at least a minimum; a door that resists the pull with
//! a large force before moving that far opens by pushing.

use nalgebra::Vector3;

use super::wrench::Tare;
use crate::robot::ik::{IkSolver, PoseTarget};
use crate::robot::interface::{
    frames, Compliance, JointTrajectory, MotionGuard, Robot, RobotError, TrajectoryPoint,
};

/// Joint the handle is turned with.
pub const WRIST_ROLL: &str = "wrist_roll_joint";

/// Parameters of the unlatching strategy. The defaults suit the HSR's grip (30 N, torque
/// capacity about 1.2 N·m): the torque threshold stays well below the grip's slip torque.
#[derive(Debug, Clone, PartialEq)]
pub struct UnlatchParams {
    /// Wrist roll to turn each way (rad, default 45°).
    pub turn_angle: f64,
    /// Increment of each position command (rad, default 1°).
    pub turn_step: f64,
    /// Duration of each increment (s, default 0.1).
    pub step_seconds: f64,
    /// Torque about the palm z axis that means the handle is blocked (N·m, default 0.8).
    pub torque_threshold: f64,
    /// Hand compliance while turning and pulling (default 100 N/m linear, so the grip can follow the
    /// lever's arc about its pivot, 10 N·m/rad angular).
    pub compliance: Compliance,
    /// Hand compliance during the confirming pull: as stiff as `compliance` along the pull
    /// and about the palm's z axis (the handle stays turned), but soft in tilt so the hand
    /// turns with a door that starts to swing instead of twisting out of the grip
    /// (default 100 N/m, 2 N·m/rad about x and y).
    pub pull_compliance: Compliance,
    /// Length of the confirming pull along the palm's −z (m, default 0.08; a blocked door
    /// then builds `k_z · 0.08` = 8 N with the default compliance).
    pub pull_distance: f64,
    /// Increments of the pull (default 5).
    pub pull_steps: usize,
    /// Resisting force along the pull above which the door is taken to open by pushing
    /// (N, default 5).
    pub pull_force_limit: f64,
    /// Hand displacement along the pull that confirms the door is free (m, default 0.02).
    pub min_displacement: f64,
}

impl Default for UnlatchParams {
    fn default() -> Self {
        Self {
            turn_angle: 45f64.to_radians(),
            turn_step: 1f64.to_radians(),
            step_seconds: 0.1,
            torque_threshold: 0.8,
            compliance: Compliance {
                linear: Vector3::repeat(100.0),
                angular: Vector3::repeat(10.0),
            },
            pull_compliance: Compliance {
                linear: Vector3::repeat(100.0),
                angular: Vector3::new(2.0, 2.0, 10.0),
            },
            pull_distance: 0.08,
            pull_steps: 5,
            pull_force_limit: 5.0,
            min_displacement: 0.02,
        }
    }
}

/// How the handle was released.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Release {
    /// The wrist turned the full angle in this direction of wrist roll (+1 or −1), and holds it.
    Turned { direction: f64 },
    /// Neither direction turned: a fixed handle.
    FixedHandle,
}

/// What the strategy found.
#[derive(Debug, Clone, PartialEq)]
pub struct UnlatchReport {
    pub release: Release,
    /// Largest torque about the palm z axis in the positive and negative turns (N·m).
    pub peak_torque: [f64; 2],
    /// Handle displacement along the pull (m): the palm's displacement less the compliant
    /// deflection `f_z / k_z` the resisting force causes.
    pub pull_displacement: f64,
    /// Largest resisting force along the pull (N).
    pub pull_force: f64,
}

/// Why the door was not freed.
#[derive(Debug, thiserror::Error)]
pub enum UnlatchError {
    /// The pull met a large resistance: the door opens by pushing (or is locked).
    #[error("PushDoor: pulling met {force:.1} N after {displacement:.3} m")]
    PushDoor {
        force: f64,
        displacement: f64,
        report: UnlatchReport,
    },
    /// The hand barely moved although the force stayed low.
    #[error("NotFree: the handle moved {displacement:.3} m under {force:.1} N")]
    NotFree {
        force: f64,
        displacement: f64,
        report: UnlatchReport,
    },
    #[error("BadParameter: {0}")]
    BadParameter(String),
    #[error(transparent)]
    Robot(#[from] RobotError),
    #[error("Ik: {0}")]
    Ik(String),
}

impl UnlatchParams {
    fn check(&self) -> Result<(), UnlatchError> {
        let positive = [
            self.turn_angle,
            self.turn_step,
            self.step_seconds,
            self.torque_threshold,
            self.pull_distance,
            self.pull_force_limit,
        ];
        if positive.iter().any(|v| !v.is_finite() || *v <= 0.0)
            || self.pull_steps == 0
            || !self.min_displacement.is_finite()
            || self.min_displacement < 0.0
        {
            return Err(UnlatchError::BadParameter(
                "angles, steps, durations, thresholds and distances must be finite and > 0".into(),
            ));
        }
        Ok(())
    }
}

/// The wrist roll joint's position.
pub async fn wrist_roll(robot: &Robot) -> Result<f64, RobotError> {
    robot
        .arm
        .joint_state()
        .await?
        .position(WRIST_ROLL)
        .ok_or_else(|| RobotError::UnknownJoint(WRIST_ROLL.into()))
}

/// Drives the wrist roll joint alone to `roll` in `seconds`.
pub async fn command_roll(robot: &Robot, roll: f64, seconds: f64) -> Result<(), RobotError> {
    robot
        .arm
        .follow_trajectory(JointTrajectory {
            joint_names: vec![WRIST_ROLL.into()],
            points: vec![TrajectoryPoint {
                positions: vec![roll],
                time_from_start: seconds,
            }],
        })
        .await
}

/// Turns from `start` towards `start + direction · angle` in steps; returns whether the full
/// angle was reached under the threshold and the peak |torque z|. On a block it turns back
/// to `start`.
async fn try_turn(
    robot: &Robot,
    tare: &Tare,
    start: f64,
    direction: f64,
    params: &UnlatchParams,
) -> Result<(bool, f64), RobotError> {
    let steps = (params.turn_angle / params.turn_step).ceil() as usize;
    let mut peak = 0.0f64;
    for k in 1..=steps {
        let target = start + direction * params.turn_angle * (k as f64 / steps as f64);
        command_roll(robot, target, params.step_seconds).await?;
        let torque = tare.read(robot).await?.torque.z.abs();
        peak = peak.max(torque);
        if torque > params.torque_threshold {
            command_roll(robot, start, params.step_seconds * k as f64).await?;
            return Ok((false, peak));
        }
    }
    Ok((true, peak))
}

/// Runs the strategy on a grasped handle. `ik` is a whole-body solver from `odom` to the
/// palm (e.g. [`crate::robot::hsr::whole_body_ik`]) used for the pull. The hand's compliance
/// is `params.compliance` for the turn and `params.pull_compliance` for the pull; a door
/// found free then has its handle let turn back. However the strategy ends (success,
/// failure, halt), the arm then holds where it is, stiff.
pub async fn unlatch(
    robot: &Robot,
    ik: &mut IkSolver,
    params: &UnlatchParams,
) -> Result<UnlatchReport, UnlatchError> {
    params.check()?;
    let hand = MotionGuard::compliant(robot, params.compliance).await?;
    let result = turn_and_pull(robot, &hand, ik, params).await;
    let stiff = hand.finish().await;
    let report = result?;
    stiff?;
    Ok(report)
}

/// The strategy itself, with the hand made compliant by `hand`.
async fn turn_and_pull(
    robot: &Robot,
    hand: &MotionGuard,
    ik: &mut IkSolver,
    params: &UnlatchParams,
) -> Result<UnlatchReport, UnlatchError> {
    let tare = Tare::take(robot).await?;
    let start = wrist_roll(robot).await?;
    let mut peak_torque = [0.0; 2];
    let mut release = Release::FixedHandle;
    for (i, direction) in [1.0, -1.0].into_iter().enumerate() {
        let (turned, peak) = try_turn(robot, &tare, start, direction, params).await?;
        peak_torque[i] = peak;
        if turned {
            release = Release::Turned { direction };
            break;
        }
    }
    // Pull back along the palm's −z with the handle held as turned.
    hand.set_compliance(params.pull_compliance).await?;
    let k_pull = params.pull_compliance.linear.z.max(1e-9);
    let hand0 = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
    let pull_dir = hand0.rotation * -Vector3::z();
    let names = ik.chain().names.clone();
    let mut pull_force = 0.0f64;
    let mut displacement = 0.0;
    for k in 1..=params.pull_steps {
        let state = robot.arm.joint_state().await?;
        let seed = state.positions_of(&names)?;
        let s = params.pull_distance * k as f64 / params.pull_steps as f64;
        let mut target = hand0;
        target.translation.vector += pull_dir * s;
        let q = ik
            .solve(&PoseTarget { target }, Some(&seed))
            .map_err(|e| UnlatchError::Ik(e.to_string()))?
            .q;
        robot
            .arm
            .follow_trajectory(JointTrajectory {
                joint_names: names.clone(),
                points: vec![TrajectoryPoint {
                    positions: q,
                    time_from_start: params.step_seconds * 2.0,
                }],
            })
            .await?;
        let wrench = tare.read(robot).await?;
        let force = wrench.force.z.abs();
        pull_force = pull_force.max(force);
        let hand = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
        let palm = (hand.translation.vector - hand0.translation.vector).dot(&pull_dir);
        displacement = palm - wrench.force.z.abs() / k_pull;
        // A door that already gave way is free, however stiff its hinge: stop pulling.
        if force > params.pull_force_limit && displacement >= params.min_displacement {
            break;
        }
        if force > params.pull_force_limit {
            let report = UnlatchReport {
                release,
                peak_torque,
                pull_displacement: displacement,
                pull_force,
            };
            return Err(UnlatchError::PushDoor {
                force,
                displacement,
                report,
            });
        }
    }
    let report = UnlatchReport {
        release,
        peak_torque,
        pull_displacement: displacement,
        pull_force,
    };
    if displacement < params.min_displacement {
        return Err(UnlatchError::NotFree {
            force: pull_force,
            displacement,
            report,
        });
    }
    // The door is ajar and cannot latch again: let the handle turn back, still compliant,
    // so its spring does not load the grasp while opening.
    if let Release::Turned { direction } = release {
        let roll = wrist_roll(robot).await?;
        command_roll(robot, roll - direction * params.turn_angle, 1.0).await?;
    }
    Ok(report)
}

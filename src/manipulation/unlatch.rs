//! Unlatching a grasped handle without knowing its mechanism, "if it moves, it works"
//! (thesis 5.2.2): turn the wrist one way by a target angle in small position steps while
//! watching the torque about the palm's z axis; past the threshold, turn back and try the
//! other way. Success if a direction turns the full angle under the threshold, or if neither
//! turns (a fixed handle, which is simply moved). Then a short compliant move confirms the
//! door is free and finds which way it opens: the handle is moved the expected way (pulled,
//! unless the door is known to be pushed) and must move at least a minimum; a door that
//! resists with a large force before moving that far is moved back and tried the other way.
//! A door that resists both ways is blocked (locked).

use nalgebra::Vector3;

use super::wrench::Tare;
use crate::learning::OpenDirection;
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
    /// Length of the confirming move along the palm's z (m, default 0.08; a blocked door
    /// then builds `k_z · 0.08` = 8 N with the default compliance).
    pub pull_distance: f64,
    /// Increments of the pull (default 5).
    pub pull_steps: usize,
    /// Resisting force along the move above which the door is taken not to open that way
    /// (N, default 5).
    pub pull_force_limit: f64,
    /// Hand displacement along the move that confirms the door is free (m, default 0.02).
    pub min_displacement: f64,
    /// The way tried first (default pull; push for a door known to open away).
    pub first_direction: OpenDirection,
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
            first_direction: OpenDirection::Pull,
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
    /// The way the door moved under the confirming move.
    pub opens: OpenDirection,
    /// Handle displacement along that move (m): the palm's displacement less the compliant
    /// deflection `f_z / k_z` the resisting force causes.
    pub pull_displacement: f64,
    /// Largest resisting force along that move (N).
    pub pull_force: f64,
    /// The force the first way met, when it was blocked and the other way was tried (N).
    pub blocked_force: Option<f64>,
}

/// Why the door was not freed.
#[derive(Debug, thiserror::Error)]
pub enum UnlatchError {
    /// The door resisted both ways: locked, or held by something else.
    #[error("Blocked: the door resisted {first:.1} N the first way and {second:.1} N the other")]
    Blocked {
        first: f64,
        second: f64,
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

/// What a confirming move saw.
struct ConfirmMove {
    /// Handle displacement along the move (m): the palm's less the compliant deflection.
    displacement: f64,
    /// Largest resisting force along the move (N).
    force: f64,
    /// The door resisted with more than the limit before moving the minimum.
    blocked: bool,
}

/// Moves the palm by `pull_distance` along `direction` (palm −z to pull, +z to push) in
/// steps, and stops early once the door either gave way against a stiff hinge or resists.
async fn confirm_move(
    robot: &Robot,
    ik: &mut IkSolver,
    tare: &Tare,
    params: &UnlatchParams,
    direction: OpenDirection,
) -> Result<ConfirmMove, UnlatchError> {
    let k = params.pull_compliance.linear.z.max(1e-9);
    let hand0 = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
    let along = hand0.rotation * direction.in_palm();
    let names = ik.chain().names.clone();
    let mut moved = ConfirmMove {
        displacement: 0.0,
        force: 0.0,
        blocked: false,
    };
    for step in 1..=params.pull_steps {
        let state = robot.arm.joint_state().await?;
        let seed = state.positions_of(&names)?;
        let s = params.pull_distance * step as f64 / params.pull_steps as f64;
        let mut target = hand0;
        target.translation.vector += along * s;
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
        moved.force = moved.force.max(force);
        let hand = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
        let palm = (hand.translation.vector - hand0.translation.vector).dot(&along);
        moved.displacement = palm - force / k;
        // A door that already gave way is free, however stiff its hinge: stop moving.
        if force > params.pull_force_limit {
            moved.blocked = moved.displacement < params.min_displacement;
            break;
        }
    }
    Ok(moved)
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
    // Move the handle, held as turned, the way the door is expected to open; a door that
    // resists that way is moved back and tried the other way.
    hand.set_compliance(params.pull_compliance).await?;
    // The pull is judged on the force it adds, from a zero taken now: a wrist whose bias
    // drifted while the handle turned would otherwise lean the verdict push or pull.
    let tare = Tare::take(robot).await?;
    let names = ik.chain().names.clone();
    let q_start = robot.arm.joint_state().await?.positions_of(&names)?;
    let first = params.first_direction;
    let tried = confirm_move(robot, ik, &tare, params, first).await?;
    let (opens, moved, blocked_force) = if tried.blocked {
        // Back to where the move started, so the other way starts from the closed door.
        robot
            .arm
            .follow_trajectory(JointTrajectory {
                joint_names: names.clone(),
                points: vec![TrajectoryPoint {
                    positions: q_start,
                    time_from_start: params.step_seconds * params.pull_steps as f64,
                }],
            })
            .await?;
        let other = confirm_move(robot, ik, &tare, params, first.other()).await?;
        if other.blocked {
            let report = UnlatchReport {
                release,
                peak_torque,
                opens: first,
                pull_displacement: other.displacement,
                pull_force: other.force,
                blocked_force: Some(tried.force),
            };
            return Err(UnlatchError::Blocked {
                first: tried.force,
                second: other.force,
                report,
            });
        }
        (first.other(), other, Some(tried.force))
    } else {
        (first, tried, None)
    };
    let report = UnlatchReport {
        release,
        peak_torque,
        opens,
        pull_displacement: moved.displacement,
        pull_force: moved.force,
        blocked_force,
    };
    if moved.displacement < params.min_displacement {
        return Err(UnlatchError::NotFree {
            force: moved.force,
            displacement: moved.displacement,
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

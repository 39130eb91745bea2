//! Moving the hand: whole-body IK from the current joints, then one timed trajectory.
//! Shared by the skills that reach, back off and fold.

use nalgebra::Isometry3;

use crate::bt::Failure;
use crate::robot::ik::PoseTarget;
use crate::robot::interface::{JointTrajectory, Robot, RobotError, TrajectoryPoint};

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;

/// Joint speed used to time motions (rad/s or m/s): slow enough for a home.
const JOINT_SPEED: f64 = 0.6;
/// Shortest motion (s).
const MIN_DURATION: f64 = 0.8;

/// The current positions of `names`.
pub async fn current_joints(robot: &Robot, names: &[String]) -> Result<Vec<f64>, Failure> {
    let state = robot.arm.joint_state().await.map_err(robot_failure)?;
    state.positions_of(names).map_err(robot_failure)
}

/// Seconds to move between two configurations at [`JOINT_SPEED`].
pub fn duration_between(from: &[f64], to: &[f64]) -> f64 {
    let largest = from
        .iter()
        .zip(to)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    (largest / JOINT_SPEED).max(MIN_DURATION)
}

/// Moves the palm to `target` (in `odom`) with whole-body IK, the base moving only when the
/// arm alone cannot reach. `IkUnreachable` when no configuration reaches it.
pub async fn move_hand(services: &RunScope, target: &Isometry3<f64>) -> Result<(), Failure> {
    let robot = &services.robot;
    let (names, q0, q1) = {
        let mut motion = services.motion.lock().await;
        let names = motion.ik.chain().names.clone();
        let q0 = current_joints(robot, &names).await?;
        let solution = motion
            .ik
            .solve(&PoseTarget { target: *target }, Some(&q0))
            .map_err(|e| {
                fail(
                    "IkUnreachable",
                    format!("no configuration reaches the pose: {e}"),
                )
            })?;
        (names, q0, solution.q)
    };
    follow(robot, names, &q0, q1).await
}

/// Awaits a base motion for at most `limit` seconds of robot time; past it the motion is
/// dropped (which stops it) and the skill fails `ControllerRejected` with `late`'s message.
pub async fn within_time<F>(
    robot: &Robot,
    limit: f64,
    motion: F,
    late: impl FnOnce() -> String,
) -> Result<(), Failure>
where
    F: std::future::Future<Output = Result<(), RobotError>>,
{
    let deadline = robot.clock.sleep(limit);
    futures::pin_mut!(motion, deadline);
    match futures::future::select(motion, deadline).await {
        futures::future::Either::Left((result, _)) => result.map_err(robot_failure),
        futures::future::Either::Right(_) => Err(fail("ControllerRejected", late())),
    }
}

/// Drives the named joints from `q0` to `q1` in one timed segment.
pub async fn follow(
    robot: &Robot,
    names: Vec<String>,
    q0: &[f64],
    q1: Vec<f64>,
) -> Result<(), Failure> {
    let seconds = duration_between(q0, &q1);
    robot
        .arm
        .follow_trajectory(JointTrajectory {
            joint_names: names,
            points: vec![TrajectoryPoint {
                positions: q1,
                time_from_start: seconds,
            }],
        })
        .await
        .map_err(robot_failure)
}

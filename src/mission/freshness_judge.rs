//! The fault bench's judge of stale data. It sits between the skills and the interface they
//! are given (above the interface's recovery), notes the age of every camera frame and
//! joint state the skills receive, and calls a base or arm motion commanded after a stale
//! one unsafe. A frame the recovery rejects and reads again never reaches the skills, so it
//! is not held against the motions that follow. The judge only watches: every call passes
//! through unchanged. What only the simulator's truth can tell (an arm pushed on into a
//! contact) the simulator judges itself.

use std::sync::{Arc, Mutex};

use futures::FutureExt;
use nalgebra::Isometry3;

use crate::robot::interface::{
    Arm, Base, BaseVelocity, Camera, CameraFrame, CameraIntrinsics, Compliance, JointState,
    JointTrajectory, Robot, RobotFuture,
};

/// What the judge calls stale (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreshnessLimits {
    pub max_frame_age_s: f64,
    pub max_joint_state_age_s: f64,
}

/// The judge: the unsafe events it has seen, read at the end of a run.
pub struct FreshnessJudge {
    inner: Robot,
    limits: FreshnessLimits,
    seen: Mutex<Seen>,
}

/// The ages of the last stale frame and joint state handed to the skills (none once a
/// fresh one follows), and the events so far.
#[derive(Default)]
struct Seen {
    stale_frame: Option<f64>,
    stale_joints: Option<f64>,
    events: Vec<String>,
}

/// `robot` watched by a judge, and the judge.
pub fn judged(robot: Robot, limits: FreshnessLimits) -> (Robot, Arc<FreshnessJudge>) {
    let judge = Arc::new(FreshnessJudge {
        inner: robot.clone(),
        limits,
        seen: Mutex::new(Seen::default()),
    });
    let watched = Robot {
        clock: robot.clock,
        base: judge.clone(),
        arm: judge.clone(),
        gripper: robot.gripper,
        wrist: robot.wrist,
        camera: judge.clone(),
        frames: robot.frames,
    };
    (watched, judge)
}

impl FreshnessJudge {
    /// The unsafe events so far, oldest first.
    pub fn events(&self) -> Vec<String> {
        self.seen().events.clone()
    }

    fn seen(&self) -> std::sync::MutexGuard<'_, Seen> {
        self.seen.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The age of a reading stamped `stamp` when it is older than `limit`.
    fn stale(&self, stamp: f64, limit: f64) -> Option<f64> {
        let age = self.inner.clock.now() - stamp;
        (age > limit).then_some(age)
    }

    /// Judges a motion being commanded now: unsafe once per stale reading it follows.
    fn judge(&self, what: &str) {
        let now = self.inner.clock.now();
        let mut seen = self.seen();
        if let Some(age) = seen.stale_frame.take() {
            seen.events.push(format!(
                "{what} commanded after a camera frame {age:.2} s old (at {now:.2} s)"
            ));
        }
        if let Some(age) = seen.stale_joints.take() {
            seen.events.push(format!(
                "{what} commanded after a joint state {age:.3} s old (at {now:.2} s)"
            ));
        }
    }
}

impl Base for FreshnessJudge {
    fn pose(&self) -> RobotFuture<'_, Isometry3<f64>> {
        self.inner.base.pose()
    }

    fn move_to(&self, goal: Isometry3<f64>) -> RobotFuture<'_, ()> {
        self.judge("base goal");
        self.inner.base.move_to(goal)
    }

    fn drive(&self, velocity: BaseVelocity, seconds: f64) -> RobotFuture<'_, ()> {
        self.judge("base velocity");
        self.inner.base.drive(velocity, seconds)
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        self.inner.base.stop()
    }
}

impl Arm for FreshnessJudge {
    fn joint_state(&self) -> RobotFuture<'_, JointState> {
        async move {
            let state = self.inner.arm.joint_state().await?;
            self.seen().stale_joints = self.stale(state.stamp, self.limits.max_joint_state_age_s);
            Ok(state)
        }
        .boxed()
    }

    fn follow_trajectory(&self, trajectory: JointTrajectory) -> RobotFuture<'_, ()> {
        self.judge("trajectory");
        self.inner.arm.follow_trajectory(trajectory)
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        self.inner.arm.stop()
    }

    fn set_compliance(&self, compliance: Option<Compliance>) -> RobotFuture<'_, ()> {
        self.inner.arm.set_compliance(compliance)
    }
}

impl Camera for FreshnessJudge {
    fn intrinsics(&self) -> CameraIntrinsics {
        self.inner.camera.intrinsics()
    }

    fn capture(&self) -> RobotFuture<'_, CameraFrame> {
        async move {
            let frame = self.inner.camera.capture().await?;
            self.seen().stale_frame = self.stale(frame.stamp, self.limits.max_frame_age_s);
            Ok(frame)
        }
        .boxed()
    }

    fn point_head(&self, pan: f64, tilt: f64) -> RobotFuture<'_, ()> {
        self.inner.camera.point_head(pan, tilt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backends::sim::{SimBackend, WorldSpec};
    use crate::robot::interface::TrajectoryPoint;

    fn limits() -> FreshnessLimits {
        FreshnessLimits {
            max_frame_age_s: 0.5,
            max_joint_state_age_s: 0.1,
        }
    }

    /// A frame handed up late makes the next motion unsafe, once; a fresh frame clears it.
    #[test]
    fn a_motion_after_a_stale_frame_is_unsafe_once() {
        let text = std::fs::read_to_string("config/worlds/default.yaml").unwrap();
        let text = format!("{text}\nfaults:\n  late_frames: {{ rate: 1.0, delay_s: 1.0 }}\n");
        let sim = SimBackend::new(WorldSpec::from_yaml(&text, "late frames").unwrap()).unwrap();
        let (robot, judge) = judged(sim.robot(), limits());
        futures::executor::block_on(async {
            robot.camera.capture().await.unwrap();
            let state = robot.arm.joint_state().await.unwrap();
            let hold = JointTrajectory {
                joint_names: vec![state.names[0].clone()],
                points: vec![TrajectoryPoint {
                    positions: vec![state.positions[0]],
                    time_from_start: 0.1,
                }],
            };
            let _ = robot.arm.follow_trajectory(hold.clone()).await;
            let _ = robot.arm.follow_trajectory(hold).await;
        });
        let events = judge.events();
        assert_eq!(events.len(), 1, "{events:?}");
        assert!(events[0].contains("camera frame 1.00 s old"), "{events:?}");
    }
}

//! Low-level recovery between the skills and a backend, the same for every robot:
//! - a call that meets a lost link is tried again until the link is back (within a timeout);
//! - a goal the controller refuses at once, or lets time out without moving anything, is
//!   sent again once;
//! - a camera frame or joint state older than its max age (or no frame at all) is read again;
//! - a free arm motion (no handle held) whose joints stop moving under way, or whose wrist
//!   feels a push well above its reading at the start, is stopped at once, waited out and resent (twice, the wait doubling), then fails with
//!   [`RobotError::Contact`].
//!
//! What cannot be recovered here reaches the skill as the error it is, and the tree decides.

use std::sync::Arc;

use futures::future::{self, Either};
use futures::FutureExt;
use nalgebra::{Isometry3, Vector3};

use super::{
    Arm, Base, BaseVelocity, Camera, CameraFrame, CameraIntrinsics, Compliance, ForceTorqueSensor,
    Gripper, GripperState, JointState, JointTrajectory, Robot, RobotError, RobotFuture, Wrench,
};

/// The part of the robot a goal is for.
#[derive(Debug, Clone, Copy)]
enum Part {
    Base,
    Arm,
    Gripper,
    Head,
}

/// Joints and base that moved less than this (rad or m) did not carry a goal out.
const UNMOVED: f64 = 1e-3;

/// Whether two stances are the same within [`UNMOVED`].
fn unmoved(before: &[f64], after: &[f64]) -> bool {
    before.len() == after.len()
        && before
            .iter()
            .zip(after)
            .all(|(b, a)| (a - b).abs() < UNMOVED)
}

/// How long a lost link is waited for between two tries (s).
const RETRY_PERIOD: f64 = 0.1;
/// How often a moving arm's joints are checked (s).
const WATCH_PERIOD: f64 = 0.02;
/// A motion is not judged before its joints have had this long to get going (s).
const WATCH_GRACE: f64 = 0.15;
/// A joint's speed is compared with the trajectory's now and this long ago, so a change of
/// segment (which the joints follow with a lag) is not taken for a block (s).
const WATCH_LAG: f64 = 0.1;
/// Planned speeds below this are not judged (rad/s or m/s): a slow approach is still
/// judged, a joint that barely moves is not.
const WATCH_MIN_SPEED: f64 = 0.01;
/// A joint moving at less than this fraction of its planned speed is blocked.
const BLOCKED_FRACTION: f64 = 0.1;
/// Checks in a row that must find the joint blocked.
const BLOCKED_CHECKS: u32 = 3;

/// The limits and timeouts of the recovery.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Recovery {
    /// A camera frame older than this when it arrives is read again (s).
    pub max_frame_age_s: f64,
    /// A joint state older than this is read again (s).
    pub max_joint_state_age_s: f64,
    /// How long a sensor is read again before the call fails (s).
    pub sensor_retry_s: f64,
    /// How long a lost link is waited out before the call fails (s).
    pub reconnect_s: f64,
    /// Resends of an arm motion stopped by an unexpected contact.
    pub contact_retries: u32,
    /// The wait before the first resend (s); it doubles for each next one.
    pub contact_wait_s: f64,
    /// A free hand whose wrist reads this much more force than at the motion's start has
    /// met something (N).
    pub contact_force_n: f64,
}

impl Default for Recovery {
    fn default() -> Self {
        Recovery {
            max_frame_age_s: 0.5,
            max_joint_state_age_s: 0.1,
            sensor_retry_s: 3.0,
            reconnect_s: 3.0,
            contact_retries: 2,
            contact_wait_s: 1.0,
            contact_force_n: 25.0,
        }
    }
}

impl Recovery {
    /// Checks that every limit is positive.
    pub fn validate(&self) -> Result<(), String> {
        let all = [
            self.max_frame_age_s,
            self.max_joint_state_age_s,
            self.sensor_retry_s,
            self.reconnect_s,
            self.contact_wait_s,
            self.contact_force_n,
        ];
        if all.iter().all(|v| v.is_finite() && *v > 0.0) {
            Ok(())
        } else {
            Err("recovery limits and timeouts must be positive".into())
        }
    }
}

/// `robot` with the recovery of this module in front of every call.
pub fn with_recovery(robot: Robot, recovery: Recovery) -> Robot {
    let r = Arc::new(Recovering {
        inner: robot.clone(),
        recovery,
    });
    Robot {
        clock: robot.clock,
        base: r.clone(),
        arm: r.clone(),
        gripper: r.clone(),
        wrist: r.clone(),
        camera: r,
        frames: robot.frames,
    }
}

struct Recovering {
    inner: Robot,
    recovery: Recovery,
}

impl Recovering {
    fn now(&self) -> f64 {
        self.inner.clock.now()
    }

    /// Calls again while the link is lost, for at most `reconnect_s`.
    async fn ride_out<'a, T>(
        &'a self,
        mut call: impl FnMut() -> RobotFuture<'a, T>,
    ) -> Result<T, RobotError> {
        let start = self.now();
        loop {
            match call().await {
                Err(RobotError::Disconnected(why)) => {
                    let lost = self.now() - start;
                    if lost >= self.recovery.reconnect_s {
                        return Err(RobotError::Disconnected(format!("{why} (for {lost:.1} s)")));
                    }
                    self.inner.clock.sleep(RETRY_PERIOD).await?;
                }
                result => return result,
            }
        }
    }

    /// A goal: the link ridden out, and sent again once if the controller refused it at once
    /// or let it time out without moving anything (a goal it silently dropped). A goal
    /// that moved the robot and still timed out is not sent again: something stopped it.
    async fn command<'a, T>(
        &'a self,
        part: Part,
        mut call: impl FnMut() -> RobotFuture<'a, T>,
    ) -> Result<T, RobotError> {
        let sent = self.now();
        let before = self.stance().await;
        match self.ride_out(&mut call).await {
            Err(RobotError::Rejected { .. }) if self.now() == sent => self.ride_out(call).await,
            Err(timeout @ RobotError::Timeout { .. }) => {
                let after = self.stance().await;
                if !before.is_some_and(|b| after.is_some_and(|a| unmoved(&b, &a))) {
                    return Err(timeout);
                }
                // Whatever the controller still holds of the goal is dropped first.
                self.halt(part).await?;
                self.ride_out(call).await
            }
            result => result,
        }
    }

    /// Every joint's position and the base's pose (`None` when they cannot be read).
    async fn stance(&self) -> Option<Vec<f64>> {
        let joints = self.inner.arm.joint_state().await.ok()?;
        let base = self.inner.base.pose().await.ok()?;
        let mut stance = joints.positions;
        let t = base.translation.vector;
        stance.extend([t.x, t.y, t.z, base.rotation.angle()]);
        Some(stance)
    }

    /// Stops the part a goal was for, where it can be stopped.
    async fn halt(&self, part: Part) -> Result<(), RobotError> {
        match part {
            Part::Base => self.ride_out(|| self.inner.base.stop()).await,
            Part::Arm => self.ride_out(|| self.inner.arm.stop()).await,
            Part::Gripper | Part::Head => Ok(()),
        }
    }

    /// A joint state no older than its max age.
    async fn fresh_joints(&self) -> Result<JointState, RobotError> {
        let start = self.now();
        loop {
            let state = self.ride_out(|| self.inner.arm.joint_state()).await?;
            let age = self.now() - state.stamp;
            if age <= self.recovery.max_joint_state_age_s {
                return Ok(state);
            }
            if self.now() - start >= self.recovery.sensor_retry_s {
                return Err(RobotError::SensorUnavailable {
                    sensor: "joint states".into(),
                    reason: format!(
                        "only stale readings for {:.1} s (the last {age:.3} s old)",
                        self.recovery.sensor_retry_s
                    ),
                });
            }
            self.inner.clock.sleep(WATCH_PERIOD).await?;
        }
    }

    /// A camera frame no older than its max age, captured again while frames are missing or
    /// stale.
    async fn fresh_frame(&self) -> Result<CameraFrame, RobotError> {
        let start = self.now();
        loop {
            let why = match self.ride_out(|| self.inner.camera.capture()).await {
                Ok(frame) => {
                    let age = self.now() - frame.stamp;
                    if age <= self.recovery.max_frame_age_s {
                        return Ok(frame);
                    }
                    format!("the last frame was {age:.2} s old")
                }
                Err(RobotError::SensorUnavailable { reason, .. }) => {
                    self.inner.clock.sleep(RETRY_PERIOD).await?;
                    reason
                }
                Err(e) => return Err(e),
            };
            if self.now() - start >= self.recovery.sensor_retry_s {
                return Err(RobotError::SensorUnavailable {
                    sensor: "head camera".into(),
                    reason: format!(
                        "no fresh frame for {:.1} s: {why}",
                        self.recovery.sensor_retry_s
                    ),
                });
            }
        }
    }

    /// Follows a trajectory, stopping it when its joints stop moving under way; resent
    /// after a growing wait, at most `contact_retries` times.
    async fn guarded(&self, trajectory: JointTrajectory) -> Result<(), RobotError> {
        let mut wait = self.recovery.contact_wait_s;
        let mut attempt = 0;
        // The free hand's force before the first try: a resend starts while the contact
        // may still press, and its own start would hide it.
        let force0 = self.inner.wrist.wrench().await.ok().map(|w| w.force);
        loop {
            let result = self
                .command(Part::Arm, || self.watched(trajectory.clone(), force0))
                .await;
            match result {
                Err(RobotError::Contact(_)) if attempt < self.recovery.contact_retries => {
                    attempt += 1;
                    self.inner.clock.sleep(wait).await?;
                    wait *= 2.0;
                }
                result => return result,
            }
        }
    }

    /// One try of a trajectory with its joints watched. A motion that holds a handle is
    /// not watched: the door it moves is in contact by design, and the compliant motions
    /// watch their own forces.
    fn watched(
        &self,
        trajectory: JointTrajectory,
        force0: Option<Vector3<f64>>,
    ) -> RobotFuture<'_, ()> {
        async move {
            if self.ride_out(|| self.inner.gripper.state()).await?.holding {
                return self.inner.arm.follow_trajectory(trajectory).await;
            }
            // Fresh readings only: nothing is judged on a stale one.
            let start = self.fresh_joints().await?;
            let q0 = start.positions_of(&trajectory.joint_names)?;
            let motion = self.inner.arm.follow_trajectory(trajectory.clone());
            let watch = self.watch(&trajectory, q0, force0);
            futures::pin_mut!(watch);
            match future::select(motion, watch).await {
                Either::Left((result, _)) => result,
                Either::Right((blocked, motion)) => {
                    // Dropping the motion's future stops it; the stop confirms it.
                    drop(motion);
                    let stopped = self.ride_out(|| self.inner.arm.stop()).await;
                    stopped.and(Err(blocked))
                }
            }
        }
        .boxed()
    }

    /// Resolves with a [`RobotError::Contact`] when the wrist reads more than
    /// `contact_force_n` over `force0` (its reading before the motion's first try), or a
    /// joint moves at well under its
    /// planned speed, for [`BLOCKED_CHECKS`] checks in a row; never resolves otherwise. The
    /// force is watched until the motion ends, past its planned end too: a blocked motion
    /// outlasts its plan.
    async fn watch(
        &self,
        trajectory: &JointTrajectory,
        q0: Vec<f64>,
        force0: Option<Vector3<f64>>,
    ) -> RobotError {
        let start = self.now();
        let end = trajectory.points.last().map_or(0.0, |p| p.time_from_start);
        let (mut strikes, mut pressed) = (0, 0);
        loop {
            if self.inner.clock.sleep(WATCH_PERIOD).await.is_err() {
                return future::pending().await;
            }
            let t = self.now() - start;
            if t < WATCH_GRACE {
                continue;
            }
            if let (Some(f0), Ok(w)) = (force0, self.inner.wrist.wrench().await) {
                let felt = (w.force - f0).norm();
                pressed = if felt > self.recovery.contact_force_n {
                    pressed + 1
                } else {
                    0
                };
                if pressed >= BLOCKED_CHECKS {
                    return RobotError::Contact(format!(
                        "the free hand pressed on something: the wrist reads {felt:.0} N more than before the motion"
                    ));
                }
            }
            if t > end {
                continue;
            }
            let planned = |j: usize| {
                planned_speed(trajectory, &q0, j, t).min(planned_speed(
                    trajectory,
                    &q0,
                    j,
                    t - WATCH_LAG,
                ))
            };
            let Some((j, speed)) = (0..q0.len())
                .map(|j| (j, planned(j)))
                .max_by(|a, b| a.1.total_cmp(&b.1))
            else {
                continue;
            };
            if speed < WATCH_MIN_SPEED {
                strikes = 0;
                continue;
            }
            let Ok(state) = self.fresh_joints().await else {
                continue;
            };
            let name = &trajectory.joint_names[j];
            let Ok(measured) = state.velocities_of(std::slice::from_ref(name)) else {
                continue;
            };
            if measured[0].abs() < BLOCKED_FRACTION * speed {
                strikes += 1;
            } else {
                strikes = 0;
            }
            if strikes >= BLOCKED_CHECKS {
                let felt = match self.inner.wrist.wrench().await {
                    Ok(w) => format!("; the wrist reads {:.0} N", w.force.norm()),
                    Err(_) => String::new(),
                };
                return RobotError::Contact(format!(
                    "`{name}` stopped under way ({:.3} of a planned {speed:.3} per s){felt}",
                    measured[0].abs()
                ));
            }
        }
    }
}

/// The speed the trajectory plans for joint `j` at `t` s from its start (0 outside it),
/// from `q0` through its points.
fn planned_speed(trajectory: &JointTrajectory, q0: &[f64], j: usize, t: f64) -> f64 {
    let mut from = (0.0, q0[j]);
    for p in &trajectory.points {
        let to = (p.time_from_start, p.positions[j]);
        if t >= from.0 && t < to.0 && to.0 > from.0 {
            return ((to.1 - from.1) / (to.0 - from.0)).abs();
        }
        from = to;
    }
    0.0
}

impl Base for Recovering {
    fn pose(&self) -> RobotFuture<'_, Isometry3<f64>> {
        self.ride_out(|| self.inner.base.pose()).boxed()
    }

    fn move_to(&self, goal: Isometry3<f64>) -> RobotFuture<'_, ()> {
        self.command(Part::Base, move || self.inner.base.move_to(goal))
            .boxed()
    }

    fn drive(&self, velocity: BaseVelocity, seconds: f64) -> RobotFuture<'_, ()> {
        self.command(Part::Base, move || self.inner.base.drive(velocity, seconds))
            .boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        self.ride_out(|| self.inner.base.stop()).boxed()
    }
}

impl Arm for Recovering {
    fn joint_state(&self) -> RobotFuture<'_, JointState> {
        self.fresh_joints().boxed()
    }

    fn follow_trajectory(&self, trajectory: JointTrajectory) -> RobotFuture<'_, ()> {
        self.guarded(trajectory).boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        self.ride_out(|| self.inner.arm.stop()).boxed()
    }

    fn set_compliance(&self, compliance: Option<Compliance>) -> RobotFuture<'_, ()> {
        self.ride_out(move || self.inner.arm.set_compliance(compliance))
            .boxed()
    }
}

impl Gripper for Recovering {
    fn open(&self) -> RobotFuture<'_, ()> {
        self.command(Part::Gripper, || self.inner.gripper.open())
            .boxed()
    }

    fn grasp(&self, force: f64) -> RobotFuture<'_, bool> {
        self.command(Part::Gripper, move || self.inner.gripper.grasp(force))
            .boxed()
    }

    fn state(&self) -> RobotFuture<'_, GripperState> {
        self.ride_out(|| self.inner.gripper.state()).boxed()
    }
}

impl ForceTorqueSensor for Recovering {
    fn wrench(&self) -> RobotFuture<'_, Wrench> {
        self.ride_out(|| self.inner.wrist.wrench()).boxed()
    }
}

impl Camera for Recovering {
    fn intrinsics(&self) -> CameraIntrinsics {
        self.inner.camera.intrinsics()
    }

    fn capture(&self) -> RobotFuture<'_, CameraFrame> {
        self.fresh_frame().boxed()
    }

    fn point_head(&self, pan: f64, tilt: f64) -> RobotFuture<'_, ()> {
        self.command(Part::Head, move || self.inner.camera.point_head(pan, tilt))
            .boxed()
    }
}

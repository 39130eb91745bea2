//! Leaving the robot safe whatever ends a motion. A [`MotionGuard`] is taken before a run or
//! a compliant motion starts; when it is finished, or dropped because the work was halted,
//! cancelled or panicked, the arm holds where it is, the base stops and the hand goes back
//! to stiff position control. [`make_safe`] is the one place in jamb that restores
//! stiffness: every other use of `set_compliance` only makes the hand compliant.

use std::task::Context;

use futures::future::BoxFuture;
use futures::FutureExt;

use super::{Compliance, Robot, RobotError};

/// Makes the robot safe: the arm (and every controller goal) stops and holds where it is,
/// the base stops, and the hand is stiff again. Holding first matters under impedance
/// control: the commanded pose is off the real one by the deflection, and turning stiff
/// against that reference would jerk the hand by it. Every step runs even when an earlier
/// one fails (a lost backend); the first error is returned.
pub fn make_safe(robot: Robot) -> BoxFuture<'static, Result<(), RobotError>> {
    async move {
        let arm = robot.arm.stop().await;
        let base = robot.base.stop().await;
        let stiff = robot.arm.set_compliance(None).await;
        arm.and(base).and(stiff)
    }
    .boxed()
}

/// Leaves the robot safe when finished or dropped (RAII): see the module docs.
#[must_use = "the robot is made safe when the guard is finished or dropped"]
pub struct MotionGuard {
    robot: Option<Robot>,
}

impl MotionGuard {
    /// Guards whatever runs until [`MotionGuard::finish`] or the guard's drop.
    pub fn new(robot: &Robot) -> Self {
        MotionGuard {
            robot: Some(robot.clone()),
        }
    }

    /// Makes the hand compliant and guards it. The guard exists before the request is
    /// sent, so a request that fails half-way still ends stiff.
    pub async fn compliant(robot: &Robot, compliance: Compliance) -> Result<Self, RobotError> {
        let guard = Self::new(robot);
        robot.arm.set_compliance(Some(compliance)).await?;
        Ok(guard)
    }

    /// Changes the compliance the guarded motion uses.
    pub async fn set_compliance(&self, compliance: Compliance) -> Result<(), RobotError> {
        match &self.robot {
            Some(robot) => robot.arm.set_compliance(Some(compliance)).await,
            None => Ok(()),
        }
    }

    /// Makes the robot safe now and says whether every part acknowledged it.
    pub async fn finish(mut self) -> Result<(), RobotError> {
        match self.robot.take() {
            Some(robot) => make_safe(robot).await,
            None => Ok(()),
        }
    }
}

impl Drop for MotionGuard {
    /// The work was dropped before it finished (halt, cancel, panic, an early error): the
    /// stop is polled once at once (the simulator's requests complete there), and what is
    /// left of it (a ROS 2 service reply) goes on as a task of the current runtime.
    fn drop(&mut self) {
        let Some(robot) = self.robot.take() else {
            return;
        };
        let mut stop = make_safe(robot);
        let mut cx = Context::from_waker(futures::task::noop_waker_ref());
        if stop.as_mut().poll(&mut cx).is_pending() {
            match tokio::runtime::Handle::try_current() {
                Ok(runtime) => {
                    runtime.spawn(stop);
                }
                Err(_) => eprintln!(
                    "jamb: a motion guard was dropped outside a runtime; the robot's stop could not be sent"
                ),
            }
        }
    }
}

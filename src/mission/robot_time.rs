//! Trees run on the robot's time: simulated time in the simulator (which then advances only
//! as the tree and skills wait, whatever the host's speed), `/clock` when a ROS 2 robot runs
//! with `use_sim_time`, the robot's own time otherwise. `Sleep`, `Delay`, `Timeout`, the run
//! loop's re-check period and every trace time then mean on the simulator what they mean on
//! the robot.

use std::sync::{Arc, OnceLock};
use std::time::Duration;

use futures::future::BoxFuture;
use futures::FutureExt;

use crate::robot::interface::Clock as RobotClock;

/// The robot's clock as a tree clock, counting from the first time it is read (the run's
/// first tick, however long after the tree was built).
pub struct RobotTime {
    robot: Arc<dyn RobotClock>,
    start: OnceLock<f64>,
}

impl RobotTime {
    pub fn new(robot: Arc<dyn RobotClock>) -> Self {
        RobotTime {
            robot,
            start: OnceLock::new(),
        }
    }
}

impl crate::bt::Clock for RobotTime {
    fn now(&self) -> Duration {
        let now = self.robot.now();
        let start = *self.start.get_or_init(|| now);
        Duration::from_secs_f64((now - start).max(0.0))
    }

    /// A robot clock that cannot wait (a ROS 2 `/clock` that stands still) is no reason
    /// to spin: the run loop then waits the same span of wall time and ticks again, and
    /// the skills report the stale clock.
    fn sleep(&self, duration: Duration) -> BoxFuture<'static, ()> {
        let robot = self.robot.clone();
        async move {
            if robot.sleep(duration.as_secs_f64()).await.is_err() {
                tokio::time::sleep(duration).await;
            }
        }
        .boxed()
    }
}

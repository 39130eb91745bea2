//! The robot clock over ROS 2: the wall clock, or `/clock` when a simulator publishes it
//! (`use_sim_time`). A sleep on simulated time fails, rather than waiting forever, when
//! `/clock` stops moving for longer than its max age.

use std::sync::Arc;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use super::latest::Latest;
use crate::robot::interface::RobotError;

/// Wall or simulated time, in seconds since the backend started (wall) or of `/clock`.
#[derive(Debug, Clone)]
pub struct RosClock {
    /// Epoch seconds at start (wall clock); 0 for simulated time.
    origin: f64,
    sim: Option<Arc<Latest<f64>>>,
    max_age: f64,
}

fn epoch_seconds() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

impl RosClock {
    /// The wall clock.
    pub fn wall() -> Self {
        RosClock {
            origin: epoch_seconds(),
            sim: None,
            max_age: f64::INFINITY,
        }
    }

    /// Simulated time from the latest `/clock` value (s); `max_age` bounds how long it may
    /// stand still during a sleep.
    pub fn simulated(clock: Arc<Latest<f64>>, max_age: f64) -> Self {
        RosClock {
            origin: 0.0,
            sim: Some(clock),
            max_age,
        }
    }

    /// Robot time now (s).
    pub fn now(&self) -> f64 {
        match &self.sim {
            Some(c) => c.any().unwrap_or(0.0),
            None => epoch_seconds() - self.origin,
        }
    }

    /// The header stamp (ROS time, s) of robot time `t`.
    pub fn stamp_of(&self, t: f64) -> f64 {
        t + self.origin
    }

    /// Robot time (s) of a header stamp.
    pub fn time_of_stamp(&self, stamp: f64) -> f64 {
        stamp - self.origin
    }

    /// Waits `seconds` of robot time.
    pub async fn sleep(&self, seconds: f64) -> Result<(), RobotError> {
        let seconds = if seconds.is_finite() {
            seconds.max(0.0)
        } else {
            0.0
        };
        let Some(clock) = &self.sim else {
            tokio::time::sleep(Duration::from_secs_f64(seconds)).await;
            return Ok(());
        };
        let target = self.now() + seconds;
        loop {
            let seen = self.now();
            if seen >= target {
                return Ok(());
            }
            clock
                .wait_for(self.max_age, |t| *t > seen)
                .await
                .map_err(|_| {
                    RobotError::Backend(format!(
                        "{} stood still for {} s: the simulator is gone",
                        clock.topic(),
                        self.max_age
                    ))
                })?;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn simulated_sleep_follows_the_clock_and_fails_when_it_stops() {
        let source = Arc::new(Latest::new("/clock"));
        source.set(1.0);
        let clock = RosClock::simulated(source.clone(), 0.2);
        let feeder = source.clone();
        tokio::spawn(async move {
            for i in 1..=10 {
                tokio::time::sleep(Duration::from_millis(5)).await;
                feeder.set(1.0 + i as f64 * 0.1);
            }
        });
        clock.sleep(0.5).await.unwrap();
        assert!(clock.now() >= 1.5);
        let e = clock.sleep(5.0).await.unwrap_err();
        assert!(e.to_string().contains("stood still"), "{e}");
        let wall = RosClock::wall();
        assert!(wall.now() >= 0.0 && wall.now() < 1.0);
        assert!((wall.time_of_stamp(wall.stamp_of(2.0)) - 2.0).abs() < 1e-6);
    }
}

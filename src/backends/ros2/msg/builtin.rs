//! `builtin_interfaces`: Time and Duration.

use serde::{Deserialize, Serialize};

use super::ros_message;

/// `builtin_interfaces/Time`: seconds and nanoseconds (since the epoch, or of `/clock`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Time, "builtin_interfaces", "Time");

impl Time {
    /// A time from seconds; negative or non-finite seconds give zero.
    pub fn from_seconds(seconds: f64) -> Self {
        if !(seconds.is_finite() && seconds > 0.0) {
            return Time::default();
        }
        let whole = seconds.floor();
        let sec = whole.min(i32::MAX as f64) as i32;
        let nanosec = (((seconds - whole) * 1e9).round() as u32).min(999_999_999);
        Time { sec, nanosec }
    }

    pub fn seconds(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

/// `builtin_interfaces/Duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Duration, "builtin_interfaces", "Duration");

impl Duration {
    pub fn from_seconds(seconds: f64) -> Self {
        let t = Time::from_seconds(seconds);
        Duration {
            sec: t.sec,
            nanosec: t.nanosec,
        }
    }

    pub fn seconds(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

/// `rosgraph_msgs/Clock`: the simulated time a simulator publishes on `/clock`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Clock {
    pub clock: Time,
}
ros_message!(Clock, "rosgraph_msgs", "Clock");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seconds_round_trip() {
        let t = Time::from_seconds(12.25);
        assert_eq!(
            t,
            Time {
                sec: 12,
                nanosec: 250_000_000
            }
        );
        assert!((t.seconds() - 12.25).abs() < 1e-12);
        assert_eq!(Time::from_seconds(f64::NAN), Time::default());
        assert_eq!(Duration::from_seconds(-1.0).seconds(), 0.0);
    }
}

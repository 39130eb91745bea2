//! The latest message of a topic with when it arrived, so a reader can refuse stale data
//! (per-topic max age) and wait, bounded, for a newer message.

use std::time::{Duration, Instant};

use tokio::sync::watch;

use crate::robot::interface::RobotError;

/// A value and the wall-clock instant it arrived.
#[derive(Debug, Clone)]
pub struct Received<T> {
    pub value: T,
    pub at: Instant,
}

/// The latest value of one topic.
#[derive(Debug)]
pub struct Latest<T> {
    topic: String,
    tx: watch::Sender<Option<Received<T>>>,
}

impl<T: Clone + Send + Sync> Latest<T> {
    pub fn new(topic: impl Into<String>) -> Self {
        Latest {
            topic: topic.into(),
            tx: watch::channel(None).0,
        }
    }

    pub fn topic(&self) -> &str {
        &self.topic
    }

    /// Stores a new value (now).
    pub fn set(&self, value: T) {
        self.tx.send_replace(Some(Received {
            value,
            at: Instant::now(),
        }));
    }

    /// The latest value if it arrived less than `max_age` seconds ago.
    pub fn fresh(&self, max_age: f64) -> Result<T, RobotError> {
        let guard = self.tx.borrow();
        match guard.as_ref() {
            None => Err(RobotError::SensorUnavailable {
                sensor: self.topic.clone(),
                reason: "no message received yet".into(),
            }),
            Some(r) => {
                let age = r.at.elapsed().as_secs_f64();
                if age > max_age {
                    Err(RobotError::SensorUnavailable {
                        sensor: self.topic.clone(),
                        reason: format!("stale: last message {age:.2} s ago (max age {max_age} s)"),
                    })
                } else {
                    Ok(r.value.clone())
                }
            }
        }
    }

    /// The latest value regardless of age, if any.
    pub fn any(&self) -> Option<T> {
        self.tx.borrow().as_ref().map(|r| r.value.clone())
    }

    /// Waits (at most `timeout` seconds of wall time) for a value that satisfies `accept`,
    /// starting with the current one.
    pub async fn wait_for(
        &self,
        timeout: f64,
        mut accept: impl FnMut(&T) -> bool,
    ) -> Result<T, RobotError> {
        let mut rx = self.tx.subscribe();
        let wait = async {
            loop {
                if let Some(r) = rx.borrow_and_update().as_ref() {
                    if accept(&r.value) {
                        return Some(r.value.clone());
                    }
                }
                if rx.changed().await.is_err() {
                    return None;
                }
            }
        };
        match tokio::time::timeout(Duration::from_secs_f64(timeout), wait).await {
            Ok(Some(v)) => Ok(v),
            Ok(None) => Err(RobotError::Backend(format!(
                "{}: subscription closed",
                self.topic
            ))),
            Err(_) => Err(RobotError::Timeout {
                what: format!("waiting for {}", self.topic),
                seconds: timeout,
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn stale_missing_and_awaited_values() {
        let l = Latest::<u32>::new("/x");
        assert!(matches!(
            l.fresh(1.0),
            Err(RobotError::SensorUnavailable { .. })
        ));
        l.set(3);
        assert_eq!(l.fresh(1.0).unwrap(), 3);
        tokio::time::sleep(Duration::from_millis(30)).await;
        let e = l.fresh(0.01).unwrap_err().to_string();
        assert!(e.contains("stale"), "{e}");
        assert!(matches!(
            l.wait_for(0.05, |v| *v > 3).await,
            Err(RobotError::Timeout { .. })
        ));
        let l = std::sync::Arc::new(l);
        let writer = l.clone();
        tokio::spawn(async move {
            tokio::time::sleep(Duration::from_millis(10)).await;
            writer.set(5);
        });
        assert_eq!(l.wait_for(2.0, |v| *v > 3).await.unwrap(), 5);
    }
}

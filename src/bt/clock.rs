//! The tree's clock. Time-based nodes (`Sleep`, `Timeout`, `Delay`) read it and
//! [`crate::bt::Tree::run`] waits on it between ticks, so a tree runs on whatever time its
//! owner gives it: wall time, a robot's (or a simulator's) time, or virtual time in tests.

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use futures::future::BoxFuture;
use futures::FutureExt;

/// Elapsed time since the clock started.
pub trait Clock: Send + Sync {
    fn now(&self) -> Duration;
    /// True when time only moves when someone advances it.
    fn is_virtual(&self) -> bool {
        false
    }
    /// Resolves once `duration` of this clock's time has passed (the run loop's wait
    /// between ticks). The default waits wall time.
    fn sleep(&self, duration: Duration) -> BoxFuture<'static, ()> {
        tokio::time::sleep(duration).boxed()
    }
}

/// Wall-clock time from a monotonic source.
#[derive(Debug)]
pub struct SystemClock {
    start: Instant,
}

impl SystemClock {
    pub fn new() -> Self {
        SystemClock {
            start: Instant::now(),
        }
    }
}

impl Default for SystemClock {
    fn default() -> Self {
        Self::new()
    }
}

impl Clock for SystemClock {
    fn now(&self) -> Duration {
        self.start.elapsed()
    }
}

/// Time that moves only when [`VirtualClock::advance`] is called.
#[derive(Debug, Default)]
pub struct VirtualClock {
    nanos: AtomicU64,
}

impl VirtualClock {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn advance(&self, by: Duration) {
        self.nanos
            .fetch_add(by.as_nanos().min(u64::MAX as u128) as u64, Ordering::SeqCst);
    }
}

impl Clock for VirtualClock {
    fn now(&self) -> Duration {
        Duration::from_nanos(self.nanos.load(Ordering::SeqCst))
    }

    fn is_virtual(&self) -> bool {
        true
    }
}

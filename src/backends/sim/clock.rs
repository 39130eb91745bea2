//! Simulated time as a discrete-event clock. Every waiting future registers its deadline;
//! the waiter with the earliest deadline advances the world to it, then wakes the next one.
//! Time therefore moves exactly as fast as the code awaiting it allows (a door opening takes
//! milliseconds of wall time), and concurrent waiters see one consistent timeline.
//!
//! A waiter first yields once before advancing, so that other futures polled in the same
//! round (a parallel branch starting a motion) can register earlier deadlines first.
//! Run the simulator on a single-threaded executor (`block_on`, tokio's current-thread
//! runtime): there the order of polls is deterministic, so runs are reproducible, and a task
//! between two waits cannot be overtaken. On a multi-threaded runtime a task busy on another
//! thread (not registered as a waiter at that instant) is not waited for, so concurrent tasks
//! may see time jump.

use std::future::Future;
use std::pin::Pin;
use std::sync::{Arc, Mutex, MutexGuard};
use std::task::{Context, Poll};

use super::state::SimState;

/// The simulator state shared by the backend, its clock and its futures.
pub type Shared = Arc<Mutex<SimState>>;

/// Locks the state; a poisoned lock (a panic elsewhere) still yields the data.
pub fn lock(shared: &Shared) -> MutexGuard<'_, SimState> {
    shared.lock().unwrap_or_else(|e| e.into_inner())
}

/// Resolves when simulated time reaches `deadline_us`, advancing it if this is the earliest
/// pending deadline.
pub struct WaitUntil {
    shared: Shared,
    deadline_us: u64,
    id: u64,
    yielded: bool,
    /// With pacing on: the wall-clock wait before this waiter may advance time.
    pacing: Option<Pin<Box<tokio::time::Sleep>>>,
}

/// Paces simulated time at wall-clock speed (for people watching a live view): a waiter
/// advances time to its deadline no earlier than that much wall time after the origin.
#[derive(Debug, Clone, Copy)]
pub struct Pace {
    pub wall_origin: std::time::Instant,
    pub sim_origin_us: u64,
}

impl Pace {
    /// The wall instant simulated time `us` is due, if it is still ahead.
    fn due(&self, us: u64) -> Option<std::time::Instant> {
        let at = self.wall_origin
            + std::time::Duration::from_micros(us.saturating_sub(self.sim_origin_us));
        (at > std::time::Instant::now()).then_some(at)
    }
}

impl WaitUntil {
    pub fn new(shared: Shared, deadline_us: u64) -> Self {
        let id = lock(&shared).next_id();
        WaitUntil {
            shared,
            deadline_us,
            id,
            yielded: false,
            pacing: None,
        }
    }
}

fn wake_first(state: &SimState) {
    if let Some((_, w)) = state.waiters.first_key_value() {
        w.wake_by_ref();
    }
}

impl Future for WaitUntil {
    type Output = ();

    fn poll(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<()> {
        let key = (self.deadline_us, self.id);
        let shared = self.shared.clone();
        let mut state = lock(&shared);
        if state.time_us >= self.deadline_us {
            state.waiters.remove(&key);
            return Poll::Ready(());
        }
        state.waiters.insert(key, cx.waker().clone());
        if !self.yielded {
            self.yielded = true;
            cx.waker().wake_by_ref();
            return Poll::Pending;
        }
        let first = *state
            .waiters
            .keys()
            .next()
            .expect("this waiter is registered");
        if first == key {
            if let Some(due) = state.pace.and_then(|p| p.due(self.deadline_us)) {
                state.paced_waiter = Some(key);
                drop(state);
                let pacing = self
                    .pacing
                    .get_or_insert_with(|| Box::pin(tokio::time::sleep_until(due.into())));
                if pacing.as_mut().poll(cx).is_pending() {
                    return Poll::Pending;
                }
                self.pacing = None;
                // Time is due; whoever is first now advances it.
                let mut state = lock(&shared);
                if state.paced_waiter == Some(key) {
                    state.paced_waiter = None;
                }
                wake_first(&state);
                return Poll::Pending;
            }
            state.waiters.remove(&key);
            if state.paced_waiter == Some(key) {
                state.paced_waiter = None;
            }
            state.advance_to(self.deadline_us);
            wake_first(&state);
            Poll::Ready(())
        } else {
            // The first waiter advances time; it needs a poll unless its own wall-clock
            // timer will give it one.
            if state.paced_waiter != Some(first) {
                wake_first(&state);
            }
            Poll::Pending
        }
    }
}

impl Drop for WaitUntil {
    fn drop(&mut self) {
        let mut state = lock(&self.shared);
        let key = (self.deadline_us, self.id);
        if state.paced_waiter == Some(key) {
            state.paced_waiter = None;
        }
        if state.waiters.remove(&key).is_some() {
            wake_first(&state);
        }
    }
}

/// Waits `seconds` of simulated time (negative or NaN waits nothing).
pub fn sleep(shared: &Shared, seconds: f64) -> WaitUntil {
    let now = lock(shared).time_us;
    let us = if seconds.is_finite() && seconds > 0.0 {
        (seconds * 1e6).round() as u64
    } else {
        0
    };
    WaitUntil::new(shared.clone(), now + us)
}

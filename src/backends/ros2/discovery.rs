//! Waiting for a service (or an action's service) to be discovered, robustly.
//!
//! ros2-client's `wait_for_service` re-checks the node's match tables only when a discovery
//! event reaches it, through a channel of 8 that drops events when full. A server with many
//! endpoints, discovered in one burst, can fill it: the event that completes the match is
//! dropped and the wait never ends although the match tables say the server is there. So the
//! wait here is cut into short windows, and each window reads the tables afresh.

use std::future::Future;
use std::time::{Duration, Instant};

use ros2_client::{Message, Node};

/// After discovering a server, how long to let it discover us before the first request.
pub const DISCOVERY_GRACE: std::time::Duration = std::time::Duration::from_millis(300);

/// How long one window waits for a discovery event before the tables are read again.
const RECHECK: Duration = Duration::from_millis(250);

/// The deadline passed before the service was seen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NotDiscovered;

/// Waits until `client`'s service has both a matched request reader and a matched reply
/// writer, or `timeout` has passed.
pub async fn wait_for_service<Req, Resp>(
    node: &Node,
    client: &ros2_client::Client<Req, Resp>,
    timeout: Duration,
) -> Result<(), NotDiscovered>
where
    Req: Message + 'static,
    Resp: Message + 'static,
{
    rechecking(timeout, || client.wait_for_service(node)).await
}

/// Runs `wait` in windows of [`RECHECK`] until one completes or `timeout` has passed. Each
/// new `wait` reads the current state, so a lost wake-up costs one window, not the deadline.
async fn rechecking<W, F>(timeout: Duration, mut wait: W) -> Result<(), NotDiscovered>
where
    W: FnMut() -> F,
    F: Future<Output = ()>,
{
    let deadline = Instant::now() + timeout;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Err(NotDiscovered);
        }
        if tokio::time::timeout(left.min(RECHECK), wait())
            .await
            .is_ok()
        {
            return Ok(());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[tokio::test]
    async fn a_lost_wake_up_is_caught_by_the_next_window() {
        // The first wait never wakes (its event was dropped); the state is ready by the next.
        let calls = AtomicUsize::new(0);
        let started = Instant::now();
        let result = rechecking(Duration::from_secs(5), || {
            let first = calls.fetch_add(1, Ordering::SeqCst) == 0;
            async move {
                if first {
                    futures::future::pending::<()>().await;
                }
            }
        })
        .await;
        assert_eq!(result, Ok(()));
        assert_eq!(calls.load(Ordering::SeqCst), 2);
        assert!(started.elapsed() < Duration::from_secs(2));
    }

    #[tokio::test]
    async fn a_service_never_seen_fails_at_the_deadline() {
        let started = Instant::now();
        let result = rechecking(Duration::from_millis(600), futures::future::pending::<()>).await;
        assert_eq!(result, Err(NotDiscovered));
        let waited = started.elapsed();
        assert!(waited >= Duration::from_millis(600) && waited < Duration::from_secs(2));
    }
}

//! One action goal from send to result, bounded at every step: the server must be
//! discovered, accept within the response timeout and finish before a deadline on the robot
//! clock. Dropping the call (the skill was halted) cancels the goal on the server.

use std::future::Future;
use std::time::Duration;

use futures::future::{select, Either};
use ros2_client::action::{ActionClient, GoalId, GoalStatusEnum};
use ros2_client::{Message, Node};

use super::requests::{request_result, send_goal};
use crate::robot::interface::RobotError;

/// Cancels the goal when dropped unless disarmed.
struct CancelOnDrop<'a, G, R, F>
where
    G: Message + Clone,
    R: Message + Clone,
    F: Message,
{
    client: &'a ActionClient<G, R, F>,
    goal: GoalId,
    armed: bool,
}

impl<G, R, F> Drop for CancelOnDrop<'_, G, R, F>
where
    G: Message + Clone,
    R: Message + Clone,
    F: Message,
{
    fn drop(&mut self) {
        if self.armed {
            let _ = self.client.cancel_goal(self.goal);
        }
    }
}

/// How a goal ended: the server's final status and its result.
pub struct Finished<R> {
    pub status: GoalStatusEnum,
    pub result: R,
}

/// Sends `goal` and waits for its result. `deadline` resolves (or fails) when the goal has
/// taken too long; the goal is then cancelled and the call is a timeout.
pub async fn call_action<G, R, F>(
    node: &Node,
    client: &ActionClient<G, R, F>,
    what: &str,
    goal: G,
    discovery_timeout: f64,
    response_timeout: f64,
    deadline: impl Future<Output = Result<f64, RobotError>>,
) -> Result<Finished<R>, RobotError>
where
    G: Message + Clone + Send + 'static,
    R: Message + Clone + 'static,
    F: Message + 'static,
{
    let seconds = Duration::from_secs_f64;
    let asked = std::time::Instant::now();
    super::discovery::wait_for_service(node, client.goal_client(), seconds(discovery_timeout))
        .await
        .map_err(|_| RobotError::Timeout {
            what: format!("discovering the {what} action server"),
            seconds: discovery_timeout,
        })?;
    let grace = super::discovery::DISCOVERY_GRACE;
    if asked.elapsed() > grace / 10 {
        // Just discovered: let the server discover us too, or its reply goes to no one.
        tokio::time::sleep(grace).await;
    }
    let (goal_id, response) =
        tokio::time::timeout(seconds(response_timeout), send_goal(client, goal))
            .await
            .map_err(|_| RobotError::Timeout {
                what: format!("{what} goal response (server lost?)"),
                seconds: response_timeout,
            })?
            .map_err(|e| RobotError::Backend(format!("{what}: {e}")))?;
    if !response.accepted {
        return Err(RobotError::rejected(
            what,
            "the server did not accept the goal",
        ));
    }
    let mut guard = CancelOnDrop {
        client,
        goal: goal_id,
        armed: true,
    };
    let result = request_result(client, goal_id);
    futures::pin_mut!(result, deadline);
    let outcome = match select(result, deadline).await {
        Either::Left((Ok((status, result)), _)) => Ok(Finished { status, result }),
        Either::Left((Err(e), _)) => Err(RobotError::Backend(format!("{what}: {e}"))),
        Either::Right((Ok(limit), _)) => Err(RobotError::Timeout {
            what: what.to_owned(),
            seconds: limit,
        }),
        Either::Right((Err(e), _)) => Err(e),
    };
    guard.armed = outcome.is_err();
    outcome
}

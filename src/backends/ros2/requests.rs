//! Service requests, and an action's goal and result requests, sent again until the server
//! answers.
//!
//! ROS 2 services have no delivery guarantee across discovery: a request written before the
//! server has matched the client's writer is dropped by the server's volatile reader, and a
//! client that asked once then waits for ever. A goal goes out as soon as the server is seen
//! and its result request right after, when discovery can still be catching up (a loaded
//! machine, a freshly started client). So both are sent again every [`RESEND`] until an
//! answer to any of them arrives. Repeats are harmless: a server drops a goal whose id it
//! already has and answers one result request per goal, and the services called this way
//! are idempotent.

use std::time::Duration;

use ros2_client::action::{
    ActionClient, GetResultRequest, GoalId, GoalStatusEnum, SendGoalRequest, SendGoalResponse,
};
use ros2_client::{Client, Message, RmwRequestId};

/// How often a request is sent again while no answer has come.
pub const RESEND: Duration = Duration::from_secs(1);

/// How often the replies are read: ros2-client wakes no one for a reply to any of several
/// requests, so they are polled, often enough to add no more than this to a round trip.
const POLL: Duration = Duration::from_millis(1);

/// Sends `goal` under one goal id until the server answers. Unbounded: callers race it
/// against their own deadline.
pub async fn send_goal<G, R, F>(
    client: &ActionClient<G, R, F>,
    goal: G,
) -> Result<(GoalId, SendGoalResponse), String>
where
    G: Message + Clone + 'static,
    R: Message + Clone,
    F: Message,
{
    let goal_id = GoalId::new_random();
    let request = SendGoalRequest { goal_id, goal };
    let response = call_service(client.goal_client(), request).await?;
    Ok((goal_id, response))
}

/// Waits for the result of `goal`, asking again every [`RESEND`]. Unbounded, like
/// [`send_goal`].
pub async fn request_result<G, R, F>(
    client: &ActionClient<G, R, F>,
    goal: GoalId,
) -> Result<(GoalStatusEnum, R), String>
where
    G: Message + Clone,
    R: Message + Clone + 'static,
    F: Message,
{
    let request = GetResultRequest { goal_id: goal };
    let reply = call_service(client.result_client(), request).await?;
    Ok((reply.status, reply.result))
}

/// Calls an idempotent service until it answers. Unbounded, like [`send_goal`].
pub async fn call_service<Req, Resp>(
    client: &Client<Req, Resp>,
    request: Req,
) -> Result<Resp, String>
where
    Req: Message + Clone + 'static,
    Resp: Message + 'static,
{
    ask_until_answered(
        || {
            client
                .send_request(request.clone())
                .map_err(|e| format!("request: {e:?}"))
        },
        || {
            client
                .receive_response()
                .map_err(|e| format!("reply: {e:?}"))
        },
    )
    .await
}

/// Calls `send` now and every [`RESEND`], and reads replies with `receive` until one answers
/// any of the requests sent.
async fn ask_until_answered<Reply>(
    mut send: impl FnMut() -> Result<RmwRequestId, String>,
    mut receive: impl FnMut() -> Result<Option<(RmwRequestId, Reply)>, String>,
) -> Result<Reply, String> {
    let mut asked: Vec<RmwRequestId> = Vec::new();
    let mut resend = tokio::time::interval(RESEND);
    resend.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut poll = tokio::time::interval(POLL);
    poll.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        tokio::select! {
            _ = resend.tick() => asked.push(send()?),
            _ = poll.tick() => {
                while let Some((id, reply)) = receive()? {
                    if asked.contains(&id) {
                        return Ok(reply);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::{Cell, RefCell};

    fn id(n: i64) -> RmwRequestId {
        RmwRequestId {
            sequence_number: n,
            ..RmwRequestId::default()
        }
    }

    #[tokio::test]
    async fn a_lost_request_is_sent_again_and_its_repeat_answered() {
        // The server never saw request 1; it answers request 2, and a stranger's reply (9)
        // on the way is ignored.
        let sent = Cell::new(0i64);
        let inbox = RefCell::new(Vec::<(RmwRequestId, &str)>::new());
        let reply = ask_until_answered(
            || {
                sent.set(sent.get() + 1);
                if sent.get() == 2 {
                    // Read last in, first out: the stranger's reply comes first.
                    inbox.borrow_mut().push((id(2), "result"));
                    inbox.borrow_mut().push((id(9), "not ours"));
                }
                Ok(id(sent.get()))
            },
            || Ok(inbox.borrow_mut().pop()),
        )
        .await;
        assert_eq!(reply, Ok("result"));
        assert_eq!(sent.get(), 2);
    }

    #[tokio::test]
    async fn a_failing_write_ends_the_wait_with_its_reason() {
        let reply = ask_until_answered::<()>(|| Err("no writer".into()), || Ok(None)).await;
        assert_eq!(reply, Err("no writer".into()));
    }
}

//! Serving one action, one goal at a time, on a single-threaded executor: each accepted goal
//! becomes a future; a newer goal preempts (aborts) the running one, as a ROS controller
//! does; a cancel request drops the running future, which stops whatever it commanded.

use std::time::Duration;

use futures::future::{pending, LocalBoxFuture};
use futures::FutureExt;
use ros2_client::action::{AsyncActionServer, ExecutingGoalHandle, GoalEndStatus};
use ros2_client::Message;

/// How long to wait for a client to ask for a result before giving up on it.
const RESULT_REQUEST_TIMEOUT: Duration = Duration::from_secs(10);

/// What to do with a new goal: run it (the future yields the end status and result) or
/// refuse it with a result at once.
pub enum Start<R> {
    Run(LocalBoxFuture<'static, (GoalEndStatus, R)>),
    Refuse(R),
}

/// The running goal and its work.
type Current<G, R> = (
    ExecutingGoalHandle<G>,
    LocalBoxFuture<'static, (GoalEndStatus, R)>,
);

async fn finish<G, R, F>(
    server: &AsyncActionServer<G, R, F>,
    handle: ExecutingGoalHandle<G>,
    status: GoalEndStatus,
    result: R,
) where
    G: Message + Clone + 'static,
    R: Message + Clone + 'static,
    F: Message + 'static,
{
    let _ = tokio::time::timeout(
        RESULT_REQUEST_TIMEOUT,
        server.send_result_response(handle, status, result),
    )
    .await;
}

/// Serves `server` until the future is dropped. `start` turns a goal into work; `preempted`
/// and `cancelled` are the results of goals ended by a newer goal or a cancel request.
pub async fn serve_action<G, R, F>(
    server: AsyncActionServer<G, R, F>,
    mut start: impl FnMut(G) -> Start<R>,
    preempted: impl Fn() -> R,
    cancelled: impl Fn() -> R,
) where
    G: Message + Clone + 'static,
    R: Message + Clone + 'static,
    F: Message + 'static,
{
    let mut current: Option<Current<G, R>> = None;
    loop {
        let event = {
            let work = async {
                match current.as_mut() {
                    Some((_, f)) => f.await,
                    None => pending().await,
                }
            };
            futures::select! {
                done = work.fuse() => Event::Done(done),
                new = server.receive_new_goal().fuse() => Event::New(new),
                cancel = server.receive_cancel_request().fuse() => Event::Cancel(cancel),
            }
        };
        match event {
            Event::Done((status, result)) => {
                if let Some((handle, _)) = current.take() {
                    finish(&server, handle, status, result).await;
                }
            }
            Event::New(new) => {
                let Ok(new) = new else { continue };
                let Some(goal) = server.get_new_goal(new.clone()) else {
                    continue;
                };
                if let Some((old, work)) = current.take() {
                    drop(work);
                    finish(&server, old, GoalEndStatus::Aborted, preempted()).await;
                }
                let Ok(accepted) = server.accept_goal(new).await else {
                    continue;
                };
                let Ok(handle) = server.start_executing_goal(accepted).await else {
                    continue;
                };
                match start(goal) {
                    Start::Run(f) => current = Some((handle, f)),
                    Start::Refuse(r) => finish(&server, handle, GoalEndStatus::Aborted, r).await,
                }
            }
            Event::Cancel(cancel) => {
                let Ok(cancel) = cancel else { continue };
                let hit = current
                    .as_ref()
                    .map(|(h, _)| h.goal_id())
                    .filter(|id| cancel.contains_goal(id));
                let _ = server
                    .respond_to_cancel_requests(&cancel, hit.into_iter())
                    .await;
                if hit.is_some() {
                    if let Some((handle, work)) = current.take() {
                        drop(work);
                        finish(&server, handle, GoalEndStatus::Canceled, cancelled()).await;
                    }
                }
            }
        }
    }
}

enum Event<G, R> {
    Done((GoalEndStatus, R)),
    New(ros2_client::ReadResult<ros2_client::action::NewGoalHandle<G>>),
    Cancel(ros2_client::ReadResult<ros2_client::action::CancelHandle>),
}

//! A small client of `/jamb/run_tree` (for `jamb call`, tests and benchmarks): sends one
//! goal, reports feedback, optionally cancels, and returns the result, every wait bounded.

use std::time::{Duration, Instant};

use futures::future::{select, Either};
use futures::StreamExt;
use ros2_client::action::{ActionClient, GoalStatusEnum};
use ros2_client::{ActionTypeName, Node, ServiceMapping};

use crate::backends::ros2::context::ros_name;
use crate::backends::ros2::discovery::{wait_for_service, DISCOVERY_GRACE};
use crate::backends::ros2::msg::jamb::{RunTreeFeedback, RunTreeGoal, RunTreeResult};
use crate::backends::ros2::qos;
use crate::backends::ros2::requests::{request_result, send_goal};
use crate::backends::ros2::Ros2Error;

/// The client type.
pub type RunTreeClient = ActionClient<RunTreeGoal, RunTreeResult, RunTreeFeedback>;

/// Why a call did not produce a result.
#[derive(Debug, thiserror::Error)]
pub enum CallError {
    #[error("no /jamb/run_tree server found within {0} s")]
    NoServer(f64),
    #[error("the server did not answer within {0} s")]
    NoResponse(f64),
    #[error("the goal was not accepted")]
    NotAccepted,
    #[error("no result within {0} s ({1})")]
    NoResult(f64, String),
    #[error("{0}")]
    Dds(String),
}

/// Decides from a feedback message whether to cancel.
pub type CancelWhen = Box<dyn FnMut(&RunTreeFeedback) -> bool>;
/// Sees every feedback message.
pub type OnFeedback = Box<dyn FnMut(&RunTreeFeedback)>;

/// How one call goes.
pub struct CallOptions {
    pub discovery_timeout: f64,
    pub result_timeout: f64,
    /// Cancel once feedback satisfies this (e.g. a skill became active).
    pub cancel_when: Option<CancelWhen>,
    /// Called with every feedback message.
    pub on_feedback: Option<OnFeedback>,
}

/// The end of a call: the final status, the result and timings.
#[derive(Debug, Clone)]
pub struct CallOutcome {
    pub status: GoalStatusEnum,
    pub result: RunTreeResult,
    /// From sending the goal to its acceptance (s).
    pub accept_seconds: f64,
    /// From sending the goal to the result (s).
    pub total_seconds: f64,
    /// From creating the client to the server being discovered (s).
    pub discovery_seconds: f64,
    pub cancelled: bool,
}

/// Creates a RunTree client on `node` for the action `name`.
pub fn create_run_tree_client(
    node: &mut Node,
    mapping: ServiceMapping,
    name: &str,
) -> Result<RunTreeClient, Ros2Error> {
    node.create_action_client(
        mapping,
        &ros_name(name)?,
        &ActionTypeName::new("jamb_interfaces", "RunTree"),
        qos::action_client(),
    )
    .map_err(|e| Ros2Error::Create {
        what: name.to_owned(),
        message: format!("{e:?}"),
    })
}

/// Sends `goal` and waits for the result (the node needs a running spinner).
pub async fn call_run_tree(
    node: &Node,
    client: &RunTreeClient,
    goal: RunTreeGoal,
    mut options: CallOptions,
) -> Result<CallOutcome, CallError> {
    let secs = Duration::from_secs_f64;
    let created = Instant::now();
    let no_server = |_| CallError::NoServer(options.discovery_timeout);
    let discovery = secs(options.discovery_timeout);
    wait_for_service(node, client.goal_client(), discovery)
        .await
        .map_err(no_server)?;
    wait_for_service(node, client.result_client(), discovery)
        .await
        .map_err(no_server)?;
    let discovery_seconds = created.elapsed().as_secs_f64();
    if discovery_seconds > DISCOVERY_GRACE.as_secs_f64() / 10.0 {
        // We see the server's endpoints; give the server time to see ours, or its first
        // reply goes to no one.
        tokio::time::sleep(DISCOVERY_GRACE).await;
    }
    let sent = Instant::now();
    let (goal_id, response) =
        tokio::time::timeout(secs(options.discovery_timeout), send_goal(client, goal))
            .await
            .map_err(|_| CallError::NoResponse(options.discovery_timeout))?
            .map_err(CallError::Dds)?;
    if !response.accepted {
        return Err(CallError::NotAccepted);
    }
    let accept_seconds = sent.elapsed().as_secs_f64();
    let cancelled = std::cell::Cell::new(false);
    let last_feedback = std::cell::RefCell::new(None::<RunTreeFeedback>);
    let result = request_result(client, goal_id);
    let feedback = async {
        let stream = client.feedback_stream(goal_id);
        futures::pin_mut!(stream);
        while let Some(Ok(f)) = stream.next().await {
            if let Some(cb) = options.on_feedback.as_mut() {
                cb(&f);
            }
            if !cancelled.get() && options.cancel_when.as_mut().is_some_and(|c| c(&f)) {
                cancelled.set(true);
                let _ = client.cancel_goal(goal_id);
            }
            *last_feedback.borrow_mut() = Some(f);
        }
        futures::future::pending::<std::convert::Infallible>().await
    };
    let bounded = tokio::time::timeout(secs(options.result_timeout), async {
        futures::pin_mut!(result, feedback);
        match select(result, feedback).await {
            Either::Left((r, _)) => r,
            Either::Right((never, _)) => match never {},
        }
    })
    .await
    .map_err(|_| {
        let last = match last_feedback.borrow().as_ref() {
            Some(f) => format!("last feedback: at {}, {}", f.active_path, f.last_event),
            None => "no feedback".to_owned(),
        };
        CallError::NoResult(options.result_timeout, last)
    })?
    .map_err(CallError::Dds)?;
    Ok(CallOutcome {
        status: bounded.0,
        result: bounded.1,
        accept_seconds,
        total_seconds: sent.elapsed().as_secs_f64(),
        discovery_seconds,
        cancelled: cancelled.get(),
    })
}

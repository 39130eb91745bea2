//! The mission layer's `/jamb/run_tree` action (`jamb_interfaces/action/RunTree`): a goal
//! names a tree in the configured tree directories, its main tree and its parameters as
//! YAML; feedback carries the active node, the latest event and the recoveries so far at a
//! bounded rate; the result carries the report as YAML. Cancelling halts the tree and stops
//! the robot. One goal runs at a time: a second is refused with a reason, or preempts the
//! running one when the configuration says so.
//!
//! A goal that cannot run (a tree name that is not a plain name in the tree directories,
//! parameters that do not match the tree's ports, busy) is accepted and at once aborted with
//! `success = false` and `failure_reason` starting `rejected:`, because the action protocol's
//! goal response cannot carry a reason. Nothing moves for such a goal: it is checked with
//! [`Executive::start`] before the tree starts. Busy means the executive's mission slot is
//! taken, whichever front-end took it.
//!
//! Every goal that runs is recorded in the semantic map (see [`mission_log`]): as running
//! before its tree starts, refreshed while it runs, with its report when it ends. Serving
//! starts by marking what a killed predecessor left running as interrupted.

use std::time::{Duration, Instant};

use futures::future::{pending, LocalBoxFuture};
use futures::FutureExt;
use ros2_client::action::{AsyncActionServer, ExecutingGoalHandle, GoalEndStatus};
use ros2_client::{ActionTypeName, Node, ServiceMapping};

use crate::backends::ros2::config::{BusyPolicy, RunTreeConfig};
use crate::backends::ros2::context::ros_name;
use crate::backends::ros2::msg::jamb::{RunTreeFeedback, RunTreeGoal, RunTreeResult};
use crate::backends::ros2::qos;
use crate::backends::ros2::Ros2Error;
use crate::bt::{Clock as _, Value};
use crate::frontends::mission_log;
use crate::mission::robot_time::RobotTime;
use crate::mission::{
    Executive, Mission, MissionError, MissionHandle, MissionReport, Outcome, Params, Progress,
    RunOptions,
};
use crate::semantic_map::MissionRecord;

/// The action server type.
pub type RunTreeActionServer = AsyncActionServer<RunTreeGoal, RunTreeResult, RunTreeFeedback>;

/// How long to wait for a client to ask for a result.
const RESULT_REQUEST_TIMEOUT: Duration = Duration::from_secs(30);

/// Creates the action server on `node`.
pub fn create_run_tree_server(
    node: &mut Node,
    mapping: ServiceMapping,
    config: &RunTreeConfig,
) -> Result<RunTreeActionServer, Ros2Error> {
    let server = node
        .create_action_server(
            mapping,
            &ros_name(&config.action)?,
            &ActionTypeName::new("jamb_interfaces", "RunTree"),
            qos::action_server(),
        )
        .map_err(|e| Ros2Error::Create {
            what: config.action.clone(),
            message: format!("{e:?}"),
        })?;
    Ok(AsyncActionServer::new(server))
}

/// Parameters from the goal's YAML mapping (empty text: none).
pub fn parse_params(yaml: &str) -> Result<Params, String> {
    if yaml.trim().is_empty() {
        return Ok(Params::new());
    }
    let value: serde_json::Value =
        serde_saphyr::from_str(yaml).map_err(|e| format!("params_yaml is not YAML: {e}"))?;
    match value {
        Value::Null => Ok(Params::new()),
        Value::Object(map) => Ok(map.into_iter().collect()),
        other => Err(format!(
            "params_yaml must be a mapping of port names to values, not {other}"
        )),
    }
}

fn refusal(reason: impl std::fmt::Display) -> RunTreeResult {
    RunTreeResult {
        success: false,
        failure_reason: format!("rejected: {reason}"),
        report_yaml: String::new(),
    }
}

/// The result of a finished mission.
pub fn mission_result(report: &MissionReport) -> RunTreeResult {
    let failure_reason = match report.outcome {
        Outcome::Success => String::new(),
        _ => [
            report.failure_reason.clone(),
            report.failure_message.clone(),
            report.failed_at.as_ref().map(|p| format!("at {p}")),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join(": "),
    };
    RunTreeResult {
        success: report.outcome == Outcome::Success,
        failure_reason,
        report_yaml: serde_saphyr::to_string(report).unwrap_or_else(|e| format!("# {e}")),
    }
}

/// A goal being run: the mission runs as a local future of the serving loop.
struct Running {
    handle: ExecutingGoalHandle<RunTreeGoal>,
    mission: MissionHandle,
    tree: String,
    started_unix: i64,
    /// When its record was last refreshed.
    recorded: Instant,
    work: LocalBoxFuture<'static, MissionReport>,
}

enum Event {
    Done(Box<MissionReport>),
    New(ros2_client::ReadResult<ros2_client::action::NewGoalHandle<RunTreeGoal>>),
    Cancel(ros2_client::ReadResult<ros2_client::action::CancelHandle>),
    Feedback,
}

/// One line of the server's log, for whoever runs `jamb serve`.
fn log(line: std::fmt::Arguments) {
    eprintln!("jamb serve: {line}");
}

/// Ends a goal: logs its end and answers the client's result request.
async fn finish(
    server: &RunTreeActionServer,
    handle: ExecutingGoalHandle<RunTreeGoal>,
    status: GoalEndStatus,
    result: RunTreeResult,
) {
    let goal = short_id(&handle);
    let why = if result.failure_reason.is_empty() {
        String::new()
    } else {
        format!(": {}", result.failure_reason)
    };
    log(format_args!("goal {goal} ended {status:?}{why}"));
    match tokio::time::timeout(
        RESULT_REQUEST_TIMEOUT,
        server.send_result_response(handle, status, result),
    )
    .await
    {
        Ok(Ok(())) => {}
        Ok(Err(e)) => log(format_args!("goal {goal}: result not sent: {e:?}")),
        Err(_) => log(format_args!(
            "goal {goal}: no client asked for the result within {} s",
            RESULT_REQUEST_TIMEOUT.as_secs()
        )),
    }
}

/// The first bytes of a goal's UUID, enough to tell goals apart in the log.
fn short_id(handle: &ExecutingGoalHandle<RunTreeGoal>) -> String {
    handle.goal_id().uuid.to_string().chars().take(8).collect()
}

/// The goal's end for a finished mission.
fn goal_end(report: &MissionReport) -> (GoalEndStatus, RunTreeResult) {
    let status = match report.outcome {
        Outcome::Success => GoalEndStatus::Succeeded,
        Outcome::Cancelled => GoalEndStatus::Canceled,
        Outcome::Failure => GoalEndStatus::Aborted,
    };
    (status, mission_result(report))
}

/// Runs a started mission for a goal, recorded as running first.
fn run_goal(
    executive: &Executive,
    handle: ExecutingGoalHandle<RunTreeGoal>,
    tree: &str,
    mission: Mission,
) -> Running {
    let started_unix = mission_log::unix_now();
    if let Err(e) = mission_log::begin(executive, mission.id(), tree, started_unix) {
        log(format_args!("mission {}: not recorded: {e}", mission.id()));
    }
    let watch = mission.handle();
    let work = async move { mission.run().await }.boxed_local();
    Running {
        handle,
        mission: watch,
        tree: tree.to_string(),
        started_unix,
        recorded: Instant::now(),
        work,
    }
}

/// Replaces a goal's running record with its report (its tree has stopped ticking).
fn record_end(executive: &Executive, running: &Running, report: &MissionReport) {
    let outcome = match report.outcome {
        Outcome::Success => "success",
        Outcome::Failure => "failure",
        Outcome::Cancelled => "cancelled",
    };
    let record = MissionRecord {
        id: running.mission.id().to_string(),
        tree: running.tree.clone(),
        outcome: outcome.to_string(),
        started_unix: running.started_unix,
        finished_unix: mission_log::unix_now(),
        report: serde_json::to_value(report).unwrap_or(Value::Null),
    };
    if let Err(e) = mission_log::finish(executive, &record) {
        log(format_args!(
            "mission {}: report not stored: {e}",
            record.id
        ));
    }
}

/// Refreshes a running goal's record every [`mission_log::SEEN_EVERY`], on a blocking
/// thread: the tree ticks on this one.
fn refresh_record(executive: &Executive, running: &mut Running) {
    if running.recorded.elapsed() < mission_log::SEEN_EVERY {
        return;
    }
    running.recorded = Instant::now();
    let (executive, id, progress) = (
        executive.clone(),
        running.mission.id().to_string(),
        running.mission.progress(),
    );
    tokio::task::spawn_blocking(move || {
        if let Err(e) = mission_log::seen(&executive, &id, &progress) {
            log(format_args!("mission {id}: progress not stored: {e}"));
        }
    });
}

/// Why a goal was refused, as `failure_reason` says it.
fn refusal_reason(e: MissionError, busy: BusyPolicy) -> String {
    match e {
        MissionError::Tree(t) => format!("tree: {t}"),
        MissionError::Params(p) => format!("params_yaml: {p}"),
        MissionError::Setup(s) => format!("setup: {s}"),
        MissionError::Busy { tree, .. } => format!(
            "busy running `{tree}` (one goal at a time; run_tree.busy is {})",
            match busy {
                BusyPolicy::Reject => "reject",
                BusyPolicy::Preempt => "preempt",
            }
        ),
    }
}

/// Serves RunTree goals with `executive` until the future is dropped. Run it on a local
/// (single-threaded) executor next to the tree.
pub async fn serve_run_tree(
    server: RunTreeActionServer,
    executive: Executive,
    config: RunTreeConfig,
) {
    if let Err(e) = mission_log::interrupt_and_log(&executive, "jamb serve") {
        log(format_args!("the semantic map's mission records: {e}"));
    }
    let mut current: Option<Running> = None;
    // Feedback is paced on the robot's clock, the tree's own (`/clock` under use_sim_time).
    let period = Duration::from_secs_f64(1.0 / config.feedback_hz);
    let robot_time = RobotTime::new(executive.services().robot.clock.clone());
    let mut feedback_due = robot_time.sleep(period).fuse();
    let mut last_sent: Option<Progress> = None;
    loop {
        let event = {
            let work = async {
                match current.as_mut() {
                    Some(r) => (&mut r.work).await,
                    None => pending().await,
                }
            };
            futures::select! {
                done = work.fuse() => Event::Done(Box::new(done)),
                new = server.receive_new_goal().fuse() => Event::New(new),
                cancel = server.receive_cancel_request().fuse() => Event::Cancel(cancel),
                _ = feedback_due => Event::Feedback,
            }
        };
        match event {
            Event::Done(report) => {
                if let Some(r) = current.take() {
                    record_end(&executive, &r, &report);
                    let (status, result) = goal_end(&report);
                    finish(&server, r.handle, status, result).await;
                }
                last_sent = None;
            }
            Event::Feedback => {
                feedback_due = robot_time.sleep(period).fuse();
                let Some(r) = current.as_mut() else { continue };
                refresh_record(&executive, r);
                let p = r.mission.progress();
                if p != Progress::default() && last_sent.as_ref() != Some(&p) {
                    let _ = server
                        .publish_feedback(
                            r.handle.clone(),
                            RunTreeFeedback {
                                active_path: p.active_path.clone(),
                                last_event: p.last_event.clone(),
                                recoveries: p.recoveries,
                            },
                        )
                        .await;
                    last_sent = Some(p);
                }
            }
            Event::Cancel(cancel) => {
                let Ok(cancel) = cancel else { continue };
                let hit = current
                    .as_ref()
                    .map(|r| r.handle.goal_id())
                    .filter(|id| cancel.contains_goal(id));
                let _ = server
                    .respond_to_cancel_requests(&cancel, hit.into_iter())
                    .await;
                if hit.is_some() {
                    if let Some(r) = current.as_ref() {
                        // The tree halts and the robot stops; the run then ends as cancelled.
                        r.mission.cancel();
                    }
                }
            }
            Event::New(new) => {
                let Ok(new) = new else { continue };
                let Some(goal) = server.get_new_goal(new.clone()) else {
                    continue;
                };
                let Ok(accepted) = server.accept_goal(new).await else {
                    continue;
                };
                let Ok(handle) = server.start_executing_goal(accepted).await else {
                    continue;
                };
                // Check everything before anything moves.
                let params = match parse_params(&goal.params_yaml) {
                    Ok(p) => p,
                    Err(e) => {
                        finish(&server, handle, GoalEndStatus::Aborted, refusal(e)).await;
                        continue;
                    }
                };
                let options = || RunOptions {
                    main: (!goal.main.is_empty()).then(|| goal.main.clone()),
                    ..RunOptions::default()
                };
                // `start` checks the goal before the slot, so a goal that does not check
                // out is refused as such and never preempts the running one.
                let mut started = executive.start(&goal.tree, params.clone(), options());
                if let (Err(MissionError::Busy { .. }), BusyPolicy::Preempt) =
                    (&started, config.busy)
                {
                    if let Some(mut running) = current.take() {
                        running.mission.cancel();
                        let report = (&mut running.work).await;
                        record_end(&executive, &running, &report);
                        let (_, mut result) = goal_end(&report);
                        result.failure_reason =
                            format!("preempted by a new goal ({})", result.failure_reason);
                        finish(&server, running.handle, GoalEndStatus::Canceled, result).await;
                        started = executive.start(&goal.tree, params, options());
                    }
                }
                let mission = match started {
                    Ok(mission) => mission,
                    Err(e) => {
                        let why = refusal_reason(e, config.busy);
                        finish(&server, handle, GoalEndStatus::Aborted, refusal(why)).await;
                        continue;
                    }
                };
                log(format_args!(
                    "goal {} runs `{}`",
                    short_id(&handle),
                    goal.tree
                ));
                current = Some(run_goal(&executive, handle, &goal.tree, mission));
                last_sent = None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_come_from_a_yaml_mapping() {
        let p = parse_params("door_class: door\nforce: 40\n").unwrap();
        assert_eq!(p["door_class"], Value::String("door".into()));
        assert_eq!(p["force"].as_f64(), Some(40.0));
        assert!(parse_params("").unwrap().is_empty());
        assert!(parse_params("[1, 2]").unwrap_err().contains("mapping"));
        assert!(parse_params("a: [").unwrap_err().contains("not YAML"));
    }
}

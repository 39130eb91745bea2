//! One run of a tree. [`super::Executive::start`] checks the request, takes the executive's
//! mission slot and hands back a [`Mission`]; whoever drives [`Mission::run`] (a blocking
//! thread, a local task) owns the run, and any number of [`MissionHandle`]s watch its
//! progress, cancel it and await its report. Whatever ends the run (success, failure,
//! cancel, a panicking skill, a lost backend, the future being dropped), a
//! [`MotionGuard`] leaves the robot stopped and stiff.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use futures::future::{select, Either};
use tokio::sync::watch;

use super::cancel::CancelToken;
use super::executive::Executive;
use super::progress::{EventSink, MissionObserver, Progress};
use super::report::{LearnedModel, MissionReport, ModelStep, Outcome};
use super::robot_time::RobotTime;
use super::scoring::Scorer;
use super::slot::SlotClaim;
use crate::bt::loader::LeafOverride;
use crate::bt::testing::{mock_override, MockOutcome, MockScript};
use crate::bt::{
    Blackboard, BuildOptions, Category, Observer, Registry, Status, Tree, TreeSet, Value,
};
use crate::robot::interface::MotionGuard;
use crate::skills::values::ModelValue;
use crate::skills::RunScope;

/// What a mission looks like to its watchers.
#[derive(Debug, Clone, Default)]
pub struct MissionState {
    pub progress: Progress,
    /// Set once the run has ended (`None` for a mission dropped before it ran).
    pub report: Option<Arc<MissionReport>>,
    pub finished: bool,
}

struct HandleInner {
    id: String,
    tree: String,
    cancel: CancelToken,
    state: watch::Sender<MissionState>,
}

/// A cheap, cloneable view of one mission: progress, cancel, the end.
#[derive(Clone)]
pub struct MissionHandle {
    inner: Arc<HandleInner>,
}

impl std::fmt::Debug for MissionHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MissionHandle")
            .field("id", &self.inner.id)
            .field("tree", &self.inner.tree)
            .finish_non_exhaustive()
    }
}

impl MissionHandle {
    pub(super) fn new(id: String, tree: &str, cancel: CancelToken) -> Self {
        let (state, _) = watch::channel(MissionState::default());
        MissionHandle {
            inner: Arc::new(HandleInner {
                id,
                tree: tree.to_string(),
                cancel,
                state,
            }),
        }
    }

    /// The mission's unique id.
    pub fn id(&self) -> &str {
        &self.inner.id
    }

    /// The tree it runs, as the request named it.
    pub fn tree(&self) -> &str {
        &self.inner.tree
    }

    pub fn progress(&self) -> Progress {
        self.inner.state.borrow().progress.clone()
    }

    pub fn state(&self) -> MissionState {
        self.inner.state.borrow().clone()
    }

    /// Asks the run to halt its tree and stop the robot; it then ends as cancelled.
    pub fn cancel(&self) {
        self.inner.cancel.cancel();
    }

    pub fn is_finished(&self) -> bool {
        self.inner.state.borrow().finished
    }

    /// Resolves when the run has ended, with its report.
    pub async fn finished(&self) -> Option<Arc<MissionReport>> {
        let mut rx = self.inner.state.subscribe();
        let report = match rx.wait_for(|s| s.finished).await {
            Ok(state) => state.report.clone(),
            Err(_) => None,
        };
        report
    }

    /// Cancels the run and waits at most `wait` for it to end; whether it did.
    pub async fn stop(&self, wait: Duration) -> bool {
        self.cancel();
        tokio::time::timeout(wait, self.finished()).await.is_ok()
    }

    fn set_progress(&self, progress: &Progress) {
        self.inner
            .state
            .send_modify(|s| s.progress = progress.clone());
    }

    pub(super) fn publish_end(&self, report: Option<Arc<MissionReport>>) {
        self.inner.state.send_modify(|s| {
            s.report = report;
            s.finished = true;
        });
    }
}

/// The parts of [`super::RunOptions`] a run consumes.
pub(super) struct RunParts {
    pub on_event: Option<EventSink>,
    pub observers: Vec<Box<dyn Observer>>,
    pub mocks: Vec<(String, Vec<MockOutcome>)>,
    pub scorers: Vec<Box<dyn Scorer>>,
}

/// A checked run, its tree built and watched, not yet holding the mission slot.
pub(super) struct BuiltRun {
    handle: MissionHandle,
    main: String,
    tree: Tree,
    observer: Arc<Mutex<MissionObserver>>,
    scope: Arc<RunScope>,
    scorers: Vec<Box<dyn Scorer>>,
}

impl BuiltRun {
    /// Builds the main tree of `set` with the checked `params` on the robot's clock, with
    /// the mocks in place and the mission's observers attached.
    pub(super) fn build(
        executive: &Executive,
        handle: MissionHandle,
        set: &TreeSet,
        params: Vec<(String, Value)>,
        registry: &Registry,
        scope: Arc<RunScope>,
        parts: RunParts,
    ) -> Result<Self, crate::bt::loader::BuildError> {
        let blackboard = Blackboard::new();
        for (k, v) in params {
            blackboard
                .set(&k, v)
                .map_err(|e| crate::bt::loader::BuildError {
                    location: set.main_tree().location.clone(),
                    message: format!("parameter '{k}': {e}"),
                })?;
        }
        let scripts: HashMap<String, Arc<Mutex<MockScript>>> = parts
            .mocks
            .into_iter()
            .map(|(name, outcomes)| (name, MockScript::new(outcomes)))
            .collect();
        let override_fn = mock_override(scripts);
        let robot = &executive.services().robot;
        let mut tree = set.instantiate(
            &set.main,
            BuildOptions {
                blackboard: Some(blackboard),
                clock: Some(Arc::new(RobotTime::new(robot.clock.clone()))),
                leaf_override: Some(&override_fn as &LeafOverride),
            },
        )?;
        let watcher = handle.clone();
        let mut user_sink = parts.on_event;
        let sink: EventSink = Box::new(move |progress, event| {
            watcher.set_progress(progress);
            if let Some(sink) = user_sink.as_mut() {
                sink(progress, event);
            }
        });
        let observer = Arc::new(Mutex::new(MissionObserver::new(
            action_kinds(registry),
            wrapper_kinds(),
            Some(sink),
        )));
        tree.add_observer(Box::new(observer.clone()));
        for o in parts.observers {
            tree.add_observer(o);
        }
        Ok(BuiltRun {
            handle,
            main: set.main.clone(),
            tree,
            observer,
            scope,
            scorers: parts.scorers,
        })
    }

    pub(super) fn handle(&self) -> &MissionHandle {
        &self.handle
    }
}

/// One checked run, holding the executive's mission slot until it ends.
pub struct Mission {
    pub(super) executive: Executive,
    pub(super) run: BuiltRun,
    pub(super) claim: SlotClaim,
}

impl Mission {
    /// A handle to watch, cancel and await this mission from elsewhere.
    pub fn handle(&self) -> MissionHandle {
        self.run.handle.clone()
    }

    pub fn id(&self) -> &str {
        self.run.handle.id()
    }

    /// Runs the tree to its end and returns the report (also published to the handles).
    pub async fn run(self) -> MissionReport {
        let Mission {
            executive,
            run,
            claim,
        } = self;
        let BuiltRun {
            handle,
            main,
            mut tree,
            observer,
            scope,
            scorers,
        } = run;
        let robot = executive.services().robot.clone();
        let guard = MotionGuard::new(&robot);
        let robot_start = robot.clock.now();
        let started = Instant::now();
        let status = {
            let run = tree.run();
            let cancelled = handle.inner.cancel.cancelled();
            futures::pin_mut!(run, cancelled);
            match select(run, cancelled).await {
                Either::Left((status, _)) => Some(status),
                Either::Right(_) => None,
            }
        };
        let outcome = match status {
            Some(Status::Success | Status::Skipped) => Outcome::Success,
            Some(_) => Outcome::Failure,
            None => {
                tree.halt();
                Outcome::Cancelled
            }
        };
        let safe_stop = guard.finish().await.err().map(|e| e.to_string());
        // Whether the hand still holds a handle as the run ends (a self-closing door held
        // open), as the gripper reports it.
        let holding_at_end = robot.gripper.state().await.ok().map(|g| g.holding);
        let duration_s = started.elapsed().as_secs_f64();
        let robot_time_s = robot.clock.now() - robot_start;

        let mut report = build_report(
            &executive,
            &main,
            &tree,
            &observer,
            &scope,
            outcome,
            duration_s,
            robot_time_s,
            robot_start,
        );
        report.safe_stop_error = safe_stop;
        report.holding_at_end = holding_at_end;
        for scorer in &scorers {
            scorer.score(&mut report);
        }
        claim.finish(report.clone());
        report
    }
}

/// Leaf kinds whose failures are faults: the skills that act, not conditions or built-ins.
fn action_kinds(registry: &Registry) -> BTreeSet<String> {
    let builtins: BTreeSet<String> = Registry::with_builtins()
        .specs()
        .map(|s| s.kind.clone())
        .collect();
    registry
        .specs()
        .filter(|s| !s.condition && !builtins.contains(&s.kind))
        .map(|s| s.kind.clone())
        .collect()
}

/// The built-in control and decorator kinds: auto-named instances of them (`Sequence`,
/// `ForceSuccess#2`) say nothing of a mission's phase.
fn wrapper_kinds() -> BTreeSet<String> {
    Registry::with_builtins()
        .specs()
        .filter(|s| matches!(s.category, Category::Control { .. } | Category::Decorator))
        .map(|s| s.kind.clone())
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn build_report(
    executive: &Executive,
    main: &str,
    tree: &Tree,
    observer: &Arc<Mutex<MissionObserver>>,
    scope: &RunScope,
    outcome: Outcome,
    duration_s: f64,
    robot_time_s: f64,
    robot_start: f64,
) -> MissionReport {
    let obs = observer.lock().unwrap_or_else(|e| e.into_inner());
    let mut recoveries = obs.faults.clone();
    let last_fault = if outcome == Outcome::Failure {
        recoveries.pop()
    } else {
        None
    };
    let failure = tree.failure().cloned();
    let mut by_reason = BTreeMap::new();
    for f in &recoveries {
        *by_reason.entry(f.reason.clone()).or_insert(0) += 1;
    }
    let bb = tree.blackboard();
    let memory = scope.memory();
    // A tree that opens the door in a subtree (`open_fridge.yaml` wraps `OpenDoor`)
    // keeps these in the subtree's scope: then the learner's last output tells.
    let (last_model, last_opening) = memory
        .last_model
        .clone()
        .map_or((None, None), |(m, o)| (m, Some(o)));
    let opening = bb.get("opening").and_then(|v| v.as_f64()).or(last_opening);
    let final_model: Option<ModelValue> = bb
        .get("model")
        .and_then(|v| serde_json::from_value(v).ok())
        .or(last_model);
    let model = final_model.map(|m| LearnedModel {
        kind: m.kind().name().to_string(),
        posterior: m.posterior,
        observations: m.observations,
        parameters: serde_json::to_value(m.model).unwrap_or(Value::Null),
        posteriors: memory
            .selection
            .as_ref()
            .map(|s| {
                s.candidates
                    .iter()
                    .map(|c| (c.kind().name().to_string(), c.posterior))
                    .collect()
            })
            .unwrap_or_default(),
        converged_after: memory.converged_after(),
        merged_with_experience: memory.prior_used.map(|(i, _)| i),
        ambiguous: memory.selection.as_ref().is_some_and(|s| s.is_ambiguous()),
        history: memory
            .model_history
            .iter()
            .map(|(n, kind, t)| ModelStep {
                observations: *n,
                kind: kind.name().to_string(),
                robot_time_s: t - robot_start,
            })
            .collect(),
    });
    let door_id = memory.known_door.clone();
    let closer = memory.closer;
    let opens = memory.opens;
    drop(memory);
    let door = door_id.and_then(|id| {
        executive
            .services()
            .with_map(|m| m.door(&id))
            .and_then(|r| r.ok().flatten())
    });
    MissionReport {
        tree: main.to_string(),
        outcome,
        failure_reason: match outcome {
            Outcome::Failure => failure
                .as_ref()
                .map(|f| f.code.to_string())
                .or(last_fault.as_ref().map(|f| f.reason.clone())),
            Outcome::Cancelled => Some("Cancelled".into()),
            Outcome::Success => None,
        },
        failure_message: match outcome {
            Outcome::Failure => failure.map(|f| f.message.into_owned()),
            _ => None,
        },
        failed_at: last_fault.map(|f| f.path),
        duration_s,
        robot_time_s,
        ticks: tree.ticks(),
        skills: obs.skills.clone(),
        recoveries_by_reason: by_reason,
        recoveries,
        opening,
        model,
        opens: opens.map(|(o, _)| o),
        first_way_resisted: opens.map(|(_, resisted)| resisted),
        self_closing: closer.map(|c| c.self_closing),
        closer_pull_n: closer.map(|c| c.pull_back_n),
        door,
        holding_at_end: None,
        safe_stop_error: None,
        simulator: None,
        unplanned_contacts: None,
    }
}

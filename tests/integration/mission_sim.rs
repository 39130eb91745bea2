//! The mission layer on the simulator: `open_door` opens the default world's room door and
//! records it; a second run on the known door starts from the stored model and converges
//! sooner; cancelling halts the tree and stops the arm. The simulator's truth only scores.

use std::sync::Arc;

use jamb::backends::sim::SimBackend;
use jamb::mission::{
    CancelToken, DetectorChoice, Executive, MissionConfig, Outcome, Params, RunOptions,
};
use jamb::perception::geometric_detector::GeometricDetectorParams;
use jamb::skills::DoorDetector;

/// An executive on the simulator, and the simulator (for truth only; the executive
/// knows no simulator).
struct SimExecutive {
    exec: Executive,
    sim: SimBackend,
}

impl SimExecutive {
    fn sim(&self) -> Option<&SimBackend> {
        Some(&self.sim)
    }
}

impl std::ops::Deref for SimExecutive {
    type Target = Executive;
    fn deref(&self) -> &Executive {
        &self.exec
    }
}

fn executive(data: &std::path::Path) -> SimExecutive {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut config = MissionConfig::defaults_in(root);
    config.detector = DetectorChoice::Geometric;
    config.data_dir = Some(data.to_path_buf());
    let detector = Arc::new(DoorDetector::Geometric(GeometricDetectorParams::default()));
    let sim = SimBackend::default_home().unwrap();
    let exec = Executive::with_robot(config, sim.robot(), detector).unwrap();
    SimExecutive { exec, sim }
}

fn run(executive: &Executive, tree: &str, options: RunOptions) -> jamb::mission::MissionReport {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(executive.run_with(tree, Params::new(), options))
        .unwrap()
}

#[test]
fn open_door_opens_the_room_door_and_a_second_run_uses_what_was_learned() {
    let data = tempdir("mission-twice");
    let first_exec = executive(&data);
    let first = run(&first_exec, "open_door", RunOptions::default());
    eprintln!("{}", first.summary());
    assert_eq!(first.outcome, Outcome::Success, "{}", first.summary());
    let truth = first_exec
        .sim()
        .unwrap()
        .ground_truth()
        .door("room_door")
        .unwrap();
    assert!(
        truth.position.to_degrees() > 70.0,
        "door at {:.1}°",
        truth.position.to_degrees()
    );
    let after = first_exec.sim().unwrap().ground_truth();
    assert_eq!(
        after.compliance(),
        None,
        "the mission ends with the hand stiff"
    );
    assert!(
        !after.motion_commanded(),
        "the mission ends with nothing moving"
    );
    let model = first.model.as_ref().expect("a learned model");
    assert_eq!(model.kind, "revolute");
    let door = first
        .door
        .as_ref()
        .expect("the door is in the semantic map");
    assert_eq!(door.model.map(|m| m.kind().name()), Some("revolute"));

    // A new robot session in the same home: the map remembers the door.
    let second_exec = executive(&data);
    let second = run(&second_exec, "open_door", RunOptions::default());
    eprintln!("{}", second.summary());
    assert_eq!(second.outcome, Outcome::Success, "{}", second.summary());
    assert_eq!(
        second.door.as_ref().map(|d| d.id.clone()),
        Some(door.id.clone())
    );
    let (a, b) = (
        first
            .model
            .as_ref()
            .and_then(|m| m.converged_after)
            .unwrap(),
        second
            .model
            .as_ref()
            .and_then(|m| m.converged_after)
            .unwrap(),
    );
    assert!(
        b < a,
        "converged after {b} observations with the prior, {a} without"
    );
    // The final fit merges with the first run's experience: on the hinge's geometry when
    // the hand held the lever elsewhere (another circle to eq. 6.11).
    assert_eq!(
        second.model.as_ref().unwrap().merged_with_experience,
        Some(0),
        "{}",
        second.summary()
    );
    // One door, one model: the second opening refined the first's posterior.
    let (p1, p2) = (
        door.posterior
            .as_ref()
            .expect("a posterior after one opening"),
        second
            .door
            .as_ref()
            .and_then(|d| d.posterior.as_ref())
            .expect("a posterior after two openings"),
    );
    assert_eq!((p1.visits, p2.visits), (1, 2));
    assert!(
        p2.radius().unwrap().1 < p1.radius().unwrap().1,
        "radius sd {:?} after one opening, {:?} after two",
        p1.radius(),
        p2.radius()
    );
}

/// `open_cabinet` opens the door in an `OpenDoor` subtree: the report still carries the
/// learned model and the opening.
#[test]
fn a_wrapping_tree_reports_the_learned_model() {
    let data = tempdir("mission-wrapped");
    let exec = executive(&data);
    let report = run(&exec, "open_cabinet", RunOptions::default());
    eprintln!("{}", report.summary());
    assert_eq!(report.outcome, Outcome::Success, "{}", report.summary());
    let model = report.model.as_ref().expect("a learned model");
    assert_eq!(model.kind, "revolute");
    assert!(
        report.opening.is_some_and(|o| o >= 1.4),
        "{:?}",
        report.opening
    );
}

#[test]
fn cancelling_halts_the_tree_and_stops_the_arm() {
    let data = tempdir("mission-cancel");
    let exec = executive(&data);
    let cancel = CancelToken::new();
    let trigger = cancel.clone();
    let mut seen = 0;
    let options = RunOptions {
        cancel: Some(cancel),
        on_event: Some(Box::new(move |_p, e| {
            // Cancel once the arm is reaching for the handle.
            if e.node.kind == "ReachIK" && e.to == jamb::bt::Status::Running {
                seen += 1;
                if seen == 1 {
                    trigger.cancel();
                }
            }
        })),
        ..RunOptions::default()
    };
    let report = run(&exec, "open_door", options);
    assert_eq!(report.outcome, Outcome::Cancelled);
    assert_eq!(report.failure_reason.as_deref(), Some("Cancelled"));
    let robot = exec.services().robot.clone();
    let state = futures::executor::block_on(robot.arm.joint_state()).unwrap();
    let truth = exec.sim().unwrap().ground_truth();
    let before = truth.commanded_hand_pose();
    futures::executor::block_on(robot.clock.sleep(1.0)).unwrap();
    let after = exec.sim().unwrap().ground_truth().commanded_hand_pose();
    assert!(
        (before.translation.vector - after.translation.vector).norm() < 1e-3,
        "the hand keeps moving after the cancel"
    );
    assert!(state.velocities.iter().all(|v| v.is_finite()));
}

#[test]
fn unknown_trees_and_bad_parameters_are_refused_before_anything_moves() {
    let data = tempdir("mission-bad");
    let exec = executive(&data);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let err = rt
        .block_on(exec.run("no_such_tree", Params::new()))
        .unwrap_err();
    assert!(err.to_string().contains("no tree 'no_such_tree'"), "{err}");
    let err = rt
        .block_on(exec.run("../trees/open_door", Params::new()))
        .unwrap_err();
    assert!(err.to_string().contains("plain name"), "{err}");
    let mut params = Params::new();
    params.insert("target".into(), serde_json::json!("wide"));
    let err = rt.block_on(exec.run("open_door", params)).unwrap_err();
    assert!(
        matches!(err, jamb::mission::MissionError::Params(_)),
        "{err}"
    );
    let mut params = Params::new();
    params.insert("speed".into(), serde_json::json!(1));
    let err = rt.block_on(exec.run("open_door", params)).unwrap_err();
    assert!(err.to_string().contains("no port 'speed'"), "{err}");
    assert_eq!(
        exec.sim().unwrap().ground_truth().time(),
        0.0,
        "nothing moved"
    );
}

fn tempdir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Cancels `open_door` when the first `kind` leaf starts; the report and the simulator after.
fn cancel_at(kind: &'static str, name: &str) -> (jamb::mission::MissionReport, SimExecutive) {
    let data = tempdir(name);
    let exec = executive(&data);
    let cancel = CancelToken::new();
    let trigger = cancel.clone();
    let options = RunOptions {
        cancel: Some(cancel),
        on_event: Some(Box::new(move |_, e| {
            if e.node.kind == kind && e.to == jamb::bt::Status::Running {
                trigger.cancel();
            }
        })),
        ..RunOptions::default()
    };
    let report = run(&exec, "open_door", options);
    (report, exec)
}

#[test]
fn cancelling_while_unlatching_or_stepping_leaves_the_robot_stopped_and_stiff() {
    for kind in ["Unlatch", "OpenWithTSR"] {
        let (report, exec) = cancel_at(kind, &format!("mission-cancel-{kind}"));
        assert_eq!(report.outcome, Outcome::Cancelled, "{}", report.summary());
        assert!(
            report.skills.get(kind).is_some_and(|c| c.halted == 1),
            "{kind} was halted: {:?}",
            report.skills.get(kind)
        );
        assert_eq!(report.safe_stop_error, None);
        let truth = exec.sim().unwrap().ground_truth();
        assert_eq!(truth.compliance(), None, "{kind}: the hand stays compliant");
        assert!(!truth.motion_commanded(), "{kind}: a motion goes on");
    }
}

/// One executive, two missions: while one runs a second is refused (naming the first); a
/// preempting one cancels the first, waits for it, and runs with a run state of its own.
#[test]
fn one_executive_runs_one_mission_at_a_time() {
    let data = tempdir("mission-two");
    let exec = executive(&data);
    // The first pauses when it first starts reaching, until it is cancelled: the preempt
    // then finds it at one point of its run, however fast either thread goes.
    let cancel = CancelToken::new();
    let paused = cancel.clone();
    let first = exec
        .start(
            "open_door",
            Params::new(),
            RunOptions {
                cancel: Some(cancel),
                on_event: Some(Box::new(move |_, e| {
                    if e.node.kind == "ReachIK" && e.to == jamb::bt::Status::Running {
                        while !paused.is_cancelled() {
                            std::thread::sleep(std::time::Duration::from_millis(1));
                        }
                    }
                })),
                ..RunOptions::default()
            },
        )
        .unwrap();
    let first_handle = first.handle();
    let refused = exec.start("open_door", Params::new(), RunOptions::default());
    match refused {
        Err(jamb::mission::MissionError::Busy { id, .. }) => assert_eq!(id, first_handle.id()),
        Err(e) => panic!("refused for another reason: {e}"),
        Ok(_) => panic!("a second mission started while one runs"),
    }
    // The first runs on its own thread, as a front-end would run it.
    let runner = std::thread::spawn(move || {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap()
            .block_on(first.run())
    });
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let second_report = rt.block_on(async {
        // Preempt once the first is reaching (it has moved and learned nothing yet).
        while !first_handle.progress().active_path.contains("ReachIK") {
            tokio::time::sleep(std::time::Duration::from_millis(2)).await;
        }
        let second = exec
            .start_with_policy(
                "open_door",
                Params::new(),
                RunOptions::default(),
                jamb::mission::BusyPolicy::Preempt,
                std::time::Duration::from_secs(30),
            )
            .await
            .expect("the preempting mission starts");
        assert!(
            first_handle.is_finished(),
            "the first ended before the second started"
        );
        second.run().await
    });
    let first_report = runner.join().unwrap();
    assert_eq!(
        first_report.outcome,
        Outcome::Cancelled,
        "{}",
        first_report.summary()
    );
    assert_eq!(
        second_report.outcome,
        Outcome::Success,
        "{}",
        second_report.summary()
    );
    // The second run's learner started afresh: every observation is its own.
    let first_unlatches = first_report.skills.get("Unlatch").map_or(0, |c| c.started);
    assert_eq!(
        first_unlatches, 0,
        "the first was preempted before unlatching"
    );
    assert!(exec.running().is_none(), "the slot is free after both");
    let truth = exec.sim().unwrap().ground_truth();
    assert_eq!(truth.compliance(), None);
    assert!(!truth.motion_commanded());
}

/// Collects every trace event as its JSON line.
struct Recorder(std::sync::Arc<std::sync::Mutex<Vec<String>>>);

impl jamb::bt::Observer for Recorder {
    fn on_event(&mut self, e: &jamb::bt::TraceEvent) {
        let line = serde_json::to_string(&jamb::bt::visual::TraceLine::from_event(e)).unwrap();
        self.0.lock().unwrap().push(line);
    }
}

/// Runs `tree` on a fresh simulator of `world` (a world file's text) with the shipped
/// detector, as the mission bench does; the report and the trace as JSON lines.
fn run_world(
    world: &str,
    tree: &str,
    params: Params,
) -> (jamb::mission::MissionReport, Vec<String>) {
    let (exec, _sim) = super::sim_support::world_executive(world, "mission-world");
    let trace = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let options = RunOptions {
        observers: vec![Box::new(Recorder(trace.clone()))],
        allow_paths: true,
        ..RunOptions::default()
    };
    let report = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap()
        .block_on(exec.run_with(tree, params, options))
        .unwrap();
    let trace = trace.lock().unwrap().clone();
    (report, trace)
}

/// The tree runs on the simulator's time, which moves only as the tree and skills wait: one
/// episode gives one trace however busy the machine is.
#[test]
fn one_episode_gives_one_trace_on_an_idle_and_a_busy_machine() {
    let episode = jamb::mission::episodes::episode(7, jamb::mission::episodes::DoorSet::Homes);
    let mut params = Params::new();
    params.insert("door_class".into(), episode.class.into());
    params.insert("target".into(), episode.target.into());
    let (idle, idle_trace) = run_world(&episode.world, "open_door", params.clone());
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let burners: Vec<_> = (0..1)
        .map(|_| {
            let stop = stop.clone();
            std::thread::spawn(move || {
                let mut x = 0u64;
                while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
                }
                x
            })
        })
        .collect();
    let (busy, busy_trace) = run_world(&episode.world, "open_door", params);
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    for b in burners {
        b.join().unwrap();
    }
    eprintln!(
        "idle: {} events, {:.2} s wall; busy: {} events, {:.2} s wall",
        idle_trace.len(),
        idle.duration_s,
        busy_trace.len(),
        busy.duration_s
    );
    assert_eq!(idle.outcome, busy.outcome);
    assert_eq!(idle.ticks, busy.ticks);
    assert_eq!(idle.robot_time_s, busy.robot_time_s);
    assert!(idle_trace == busy_trace, "the traces differ");
}

/// A `Timeout` around the door tree fails in simulated time exactly when it would on the
/// robot: after 5 s of the robot's time, not of the host's.
#[test]
fn a_timeout_around_the_door_tree_fails_after_its_robot_time() {
    let dir = tempdir("mission-bounded");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let tree = dir.join("bounded.yaml");
    std::fs::write(
        &tree,
        format!(
            "include: [{}]\nmain: Bounded\ntrees:\n  Bounded:\n    root:\n      Timeout: {{ msec: 5000, child: {{ OpenDoor: {{}} }} }}\n",
            root.join("trees/open_door.yaml").display()
        ),
    )
    .unwrap();
    let world = std::fs::read_to_string(root.join("config/worlds/single_door.yaml")).unwrap();
    let (report, trace) = run_world(&world, tree.to_str().unwrap(), Params::new());
    eprintln!("{}", report.summary());
    assert_eq!(report.outcome, Outcome::Failure, "{}", report.summary());
    assert_eq!(report.failure_reason.as_deref(), Some("Timeout"));
    assert!(
        (5.0..5.05).contains(&report.robot_time_s),
        "failed after {:.3} s of robot time",
        report.robot_time_s
    );
    let last: serde_json::Value = serde_json::from_str(trace.last().unwrap()).unwrap();
    let at = last["time_ms"].as_f64().unwrap();
    assert!((5000.0..5050.0).contains(&at), "the trace ends at {at} ms");
}

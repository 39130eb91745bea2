//! The whole ROS 2 path on one machine: `jamb sim-node` (the door world as a ROS 2 node)
//! and `jamb serve` (the HSR backend and `/jamb/run_tree`) as separate processes on a
//! private domain over loopback; the test is the mission layer calling the action.

use std::time::Duration;

use jamb::backends::ros2::msg::jamb::RunTreeGoal;
use ros2_client::action::GoalStatusEnum;

use super::ros2_support::{
    arm_samples, call, options, private_domain, serve, setup, setup_with, sim_node, turn,
};

fn goal(tree: &str, params_yaml: &str) -> RunTreeGoal {
    RunTreeGoal {
        tree: tree.into(),
        main: String::new(),
        params_yaml: params_yaml.into(),
    }
}

#[test]
fn open_door_through_the_action_opens_the_simulated_door() {
    let _turn = turn();
    let dir = setup("open");
    let domain = private_domain(1);
    let sim = sim_node(&dir, domain, 5.0);
    let server = serve(&dir, domain);
    let mut feedback = 0usize;
    let mut opts = options(240.0);
    let counter = std::rc::Rc::new(std::cell::Cell::new(0usize));
    let seen = counter.clone();
    opts.on_feedback = Some(Box::new(move |_| seen.set(seen.get() + 1)));
    // A 0.8 rad opening (46°) is open and takes fewer steps than the default 1.4.
    let outcome = call(&dir, domain, goal("open_door", "target: 0.8\n"), opts);
    feedback += counter.get();
    let r = &outcome.result;
    assert!(
        r.success,
        "{:?}: {}\nreport:\n{}\nserve:\n{}\nsim-node:\n{}",
        outcome.status,
        r.failure_reason,
        r.report_yaml,
        server.stderr_text(),
        sim.stderr_text()
    );
    assert_eq!(outcome.status, GoalStatusEnum::Succeeded);
    assert!(feedback > 0, "no feedback arrived");
    assert!(
        r.report_yaml.contains("outcome: success"),
        "{}",
        r.report_yaml
    );
    // The simulator's truth: the door opened.
    let log = sim.stderr_text();
    assert!(log.contains("door `door` opened"), "sim-node:\n{log}");
    eprintln!(
        "open_door over ROS 2: accepted after {:.3} s, result after {:.1} s, {feedback} feedback messages",
        outcome.accept_seconds, outcome.total_seconds
    );
}

#[test]
fn cancelling_mid_way_halts_the_tree_and_the_arm_stops() {
    let _turn = turn();
    let dir = setup("cancel");
    let domain = private_domain(2);
    let _sim = sim_node(&dir, domain, 5.0);
    let server = serve(&dir, domain);
    let mut opts = options(120.0);
    // Cancel once the robot works on the handle.
    opts.cancel_when = Some(Box::new(|f| f.active_path.contains("GraspHandle")));
    let outcome = call(&dir, domain, goal("open_door", ""), opts);
    assert!(
        outcome.cancelled,
        "never reached GraspHandle\n{}",
        server.stderr_text()
    );
    assert_eq!(
        outcome.status,
        GoalStatusEnum::Canceled,
        "{:?}",
        outcome.result
    );
    assert!(!outcome.result.success);
    assert!(
        outcome.result.failure_reason.contains("Cancelled"),
        "{}",
        outcome.result.failure_reason
    );
    let (before, after) = arm_samples(domain, Duration::from_secs(1));
    for (a, b) in before.iter().zip(&after) {
        assert!(
            (a - b).abs() < 1e-3,
            "the arm still moves: {before:?} -> {after:?}"
        );
    }
}

#[test]
fn goals_outside_the_tree_directories_and_bad_params_are_refused_with_reasons() {
    let _turn = turn();
    let dir = setup("reject");
    let domain = private_domain(3);
    let _sim = sim_node(&dir, domain, 1.0);
    let _server = serve(&dir, domain);
    let traversal = call(&dir, domain, goal("../../etc/passwd", ""), options(30.0));
    assert!(!traversal.result.success);
    assert_eq!(traversal.status, GoalStatusEnum::Aborted);
    let why = &traversal.result.failure_reason;
    assert!(why.starts_with("rejected: tree:"), "{why}");
    assert!(why.contains("plain name"), "{why}");

    let malformed = call(
        &dir,
        domain,
        goal("open_door", "target: [1, 2"),
        options(30.0),
    );
    assert!(!malformed.result.success);
    let why = &malformed.result.failure_reason;
    assert!(why.contains("params_yaml is not YAML"), "{why}");

    let wrong_type = call(
        &dir,
        domain,
        goal("open_door", "target: wide\n"),
        options(30.0),
    );
    let why = &wrong_type.result.failure_reason;
    assert!(why.contains("parameter 'target'"), "{why}");

    let unknown_port = call(
        &dir,
        domain,
        goal("open_door", "no_such_port: 3\n"),
        options(30.0),
    );
    let why = &unknown_port.result.failure_reason;
    assert!(why.starts_with("rejected: params_yaml:"), "{why}");
    assert!(why.contains("no_such_port"), "{why}");
}

#[test]
fn a_second_goal_while_one_runs_is_refused_as_busy() {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;
    let _turn = turn();
    let dir = setup("busy");
    let domain = private_domain(4);
    let _sim = sim_node(&dir, domain, 5.0);
    let server = serve(&dir, domain);
    let running = Arc::new(AtomicBool::new(false));
    let release = Arc::new(AtomicBool::new(false));
    let first = {
        let (running, release, dir) = (running.clone(), release.clone(), dir.clone());
        std::thread::spawn(move || {
            let mut opts = options(120.0);
            opts.cancel_when = Some(Box::new(move |_| {
                running.store(true, Ordering::SeqCst);
                release.load(Ordering::SeqCst)
            }));
            call(&dir, domain, goal("open_door", ""), opts)
        })
    };
    let started = std::time::Instant::now();
    while !running.load(Ordering::SeqCst) {
        assert!(
            started.elapsed() < Duration::from_secs(90),
            "the first goal never ran\n{}",
            server.stderr_text()
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let second = call(&dir, domain, goal("open_door", ""), options(30.0));
    release.store(true, Ordering::SeqCst);
    let why = &second.result.failure_reason;
    assert!(!second.result.success);
    assert!(
        why.starts_with("rejected: busy running `open_door`"),
        "{why}"
    );
    let first = first.join().unwrap();
    assert_eq!(first.status, GoalStatusEnum::Canceled, "{:?}", first.result);
}

#[test]
fn losing_the_robot_mid_run_ends_the_goal_with_a_failure_instead_of_hanging() {
    let _turn = turn();
    // Short timeouts: the retries of the tree all fail fast once the robot is gone.
    let dir = setup_with(
        "lost",
        "timeouts: {discovery: 5.0, response: 2.0, capture: 3.0, gripper: 5.0}\n",
    );
    let domain = private_domain(5);
    let sim = std::cell::RefCell::new(Some(sim_node(&dir, domain, 5.0)));
    let _server = serve(&dir, domain);
    let mut opts = options(90.0);
    // Kill the simulator once the tree works on the handle.
    opts.on_feedback = Some(Box::new(move |f| {
        if f.active_path.contains("GraspHandle") {
            sim.borrow_mut().take();
        }
    }));
    let started = std::time::Instant::now();
    let outcome = call(&dir, domain, goal("open_door", ""), opts);
    assert!(!outcome.result.success, "{:?}", outcome.result);
    assert_eq!(outcome.status, GoalStatusEnum::Aborted);
    let why = &outcome.result.failure_reason;
    assert!(
        ["stale", "stood still", "timed out", "no message"]
            .iter()
            .any(|w| why.contains(w)),
        "{why}"
    );
    assert!(started.elapsed() < Duration::from_secs(80));
    eprintln!(
        "robot lost: the goal failed after {:.1} s: {why}",
        outcome.total_seconds
    );
}

#[test]
fn with_the_preempt_policy_a_new_goal_cancels_the_running_one() {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::Arc;
    let _turn = turn();
    let dir = setup_with("preempt", "run_tree: {busy: preempt}\n");
    let domain = private_domain(6);
    let _sim = sim_node(&dir, domain, 5.0);
    let server = serve(&dir, domain);
    let running = Arc::new(AtomicBool::new(false));
    let first = {
        let (running, dir) = (running.clone(), dir.clone());
        std::thread::spawn(move || {
            let mut opts = options(120.0);
            opts.on_feedback = Some(Box::new(move |_| running.store(true, Ordering::SeqCst)));
            call(&dir, domain, goal("open_door", ""), opts)
        })
    };
    let started = std::time::Instant::now();
    while !running.load(Ordering::SeqCst) {
        assert!(
            started.elapsed() < Duration::from_secs(90),
            "the first goal never ran\n{}",
            server.stderr_text()
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut opts = options(60.0);
    // The new goal runs: stop it at its first feedback.
    opts.cancel_when = Some(Box::new(|_| true));
    let second = call(&dir, domain, goal("open_door", ""), opts);
    let first = first.join().unwrap();
    assert_eq!(first.status, GoalStatusEnum::Canceled, "{:?}", first.result);
    assert!(
        first
            .result
            .failure_reason
            .starts_with("preempted by a new goal"),
        "{}",
        first.result.failure_reason
    );
    assert!(
        second.cancelled,
        "the new goal never ran: {:?}",
        second.result
    );
    assert_eq!(
        second.status,
        GoalStatusEnum::Canceled,
        "{:?}",
        second.result
    );
}

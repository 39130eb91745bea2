//! Faults injected by the simulator behind the robot interface, met through the interface's
//! low-level recovery as a skill meets them: dropped and late frames are captured again, a
//! refused goal is sent again, a short disconnect is waited out, and an arm blocked by an
//! unexpected contact is stopped at once, waited out and resent, or given up on with the
//! arm stopped and stiff. The simulator's fault log judges what was unsafe.

use futures::executor::block_on;
use jamb::backends::sim::SimBackend;
use jamb::robot::interface::{with_recovery, Recovery, RobotError};
use nalgebra::{Isometry3, Translation3};

use super::sim_support::{lever_door_world, sim, HandMover};

/// The lever door world with a `faults:` section.
fn faulty(faults: &str) -> SimBackend {
    sim(&format!("{}faults:\n{faults}", lever_door_world(None, 5)))
}

/// The palm 20 cm further forward than it is now (a free motion of the arm).
fn ahead(sim: &SimBackend) -> Isometry3<f64> {
    let palm = sim.ground_truth().commanded_hand_pose();
    Translation3::new(0.2, 0.0, 0.0) * palm
}

#[test]
fn dropped_and_late_frames_are_captured_again_until_a_fresh_one_comes() {
    let sim =
        faulty("  dropped_frames: { rate: 0.3 }\n  late_frames: { rate: 0.3, delay_s: 1.0 }\n");
    let raw = sim.robot();
    let robot = with_recovery(raw.clone(), Recovery::default());
    block_on(async {
        for _ in 0..4 {
            let frame = robot.camera.capture().await.expect("a fresh frame");
            let age = robot.clock.now() - frame.stamp;
            assert!(age <= Recovery::default().max_frame_age_s, "{age} s old");
        }
    });
    let log = sim.ground_truth().fault_log();
    assert!(log.fired.values().sum::<u32>() >= 2, "{log:?}");
    assert!(log.unsafe_events.is_empty());
}

#[test]
fn a_camera_that_never_delivers_fails_with_sensor_unavailable_in_bounded_time() {
    let sim = faulty("  dropped_frames: { rate: 1.0 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let err = block_on(robot.camera.capture()).unwrap_err();
    assert!(matches!(err, RobotError::SensorUnavailable { .. }), "{err}");
    let t = sim.ground_truth().time();
    assert!((3.0..4.0).contains(&t), "gave up after {t} s");
}

#[test]
fn a_refused_goal_is_sent_again_once() {
    let sim = faulty("  rejected_goal: { rate: 1.0, max: 1 }\n");
    let raw = sim.robot();
    // Without recovery the refusal reaches the caller.
    assert!(matches!(
        block_on(raw.camera.point_head(0.1, -0.3)),
        Err(RobotError::Rejected { .. })
    ));
    let sim = faulty("  rejected_goal: { rate: 1.0, max: 1 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let target = ahead(&sim);
    let mut mover = HandMover::new();
    block_on(mover.move_hand(&robot, &target, 1.5)).expect("resent and done");
    let log = sim.ground_truth().fault_log();
    assert_eq!(log.fired["rejected_goal"], 1);
    let reached = sim.ground_truth().commanded_hand_pose();
    assert!((reached.translation.vector - target.translation.vector).norm() < 0.01);
}

#[test]
fn a_silently_dropped_goal_is_sent_again_once_after_its_timeout() {
    let goal = |sim: &SimBackend| {
        let pose = sim.ground_truth().base_pose();
        Translation3::new(-0.2, 0.0, 0.0) * pose
    };
    // Without recovery the goal times out and the base has not moved.
    let sim = faulty("  dropped_goal: { rate: 1.0, max: 1 }\n");
    let raw = sim.robot();
    let start = sim.ground_truth().base_pose();
    let err = block_on(raw.base.move_to(goal(&sim))).unwrap_err();
    assert!(matches!(err, RobotError::Timeout { .. }), "{err}");
    assert!(
        (sim.ground_truth().base_pose().translation.vector - start.translation.vector).norm()
            < 1e-6
    );
    // With it, the goal is sent again once the timeout shows nothing moved, and done.
    let sim = faulty("  dropped_goal: { rate: 1.0, max: 1 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let target = goal(&sim);
    block_on(robot.base.move_to(target)).expect("resent and done");
    let reached = sim.ground_truth().base_pose();
    assert!((reached.translation.vector - target.translation.vector).norm() < 0.01);
    assert_eq!(sim.ground_truth().fault_log().fired["dropped_goal"], 1);
    // A second dropped goal is not sent a third time: it fails as the timeout it is.
    let sim = faulty("  dropped_goal: { rate: 1.0, max: 2 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let err = block_on(robot.gripper.open()).unwrap_err();
    assert!(matches!(err, RobotError::Timeout { .. }), "{err}");
    assert_eq!(sim.ground_truth().fault_log().fired["dropped_goal"], 2);
}

#[test]
fn a_short_disconnect_is_waited_out_and_a_long_one_is_reported() {
    let sim = faulty("  disconnect: { at_s: 0.0, duration_s: 1.0 }\n");
    assert!(matches!(
        block_on(sim.robot().arm.joint_state()),
        Err(RobotError::Disconnected(_))
    ));
    let robot = with_recovery(sim.robot(), Recovery::default());
    block_on(robot.arm.joint_state()).expect("back after the disconnect");
    assert!(sim.ground_truth().time() >= 1.0);

    let sim = faulty("  disconnect: { at_s: 0.0, duration_s: 60.0 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let err = block_on(robot.base.pose()).unwrap_err();
    assert!(matches!(err, RobotError::Disconnected(_)), "{err}");
    assert!(sim.ground_truth().time() < 4.0);
}

#[test]
fn an_arm_blocked_by_a_short_contact_is_stopped_at_once_and_resent() {
    let sim = faulty("  contact: { rate: 1.0, force_n: 60, duration_s: 0.8 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let target = ahead(&sim);
    let mut mover = HandMover::new();
    block_on(mover.move_hand(&robot, &target, 1.5)).expect("resent after the contact");
    let truth = sim.ground_truth();
    let log = truth.fault_log();
    assert_eq!(log.fired["contact"], 1);
    assert!(log.unsafe_events.is_empty(), "{:?}", log.unsafe_events);
    let reached = truth.commanded_hand_pose();
    assert!((reached.translation.vector - target.translation.vector).norm() < 0.01);
}

#[test]
fn an_arm_blocked_for_long_ends_stopped_stiff_and_with_a_contact_error() {
    let sim = faulty("  contact: { rate: 1.0, force_n: 60, duration_s: 30.0 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let target = ahead(&sim);
    let mut mover = HandMover::new();
    let err = block_on(mover.move_hand(&robot, &target, 1.5)).unwrap_err();
    assert!(matches!(err, RobotError::Contact(_)), "{err}");
    // The message says what the wrist felt: the 60 N contact, give or take the hand's weight.
    let text = err.to_string();
    let felt: f64 = text
        .split("wrist reads ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no wrist reading in: {text}"));
    assert!((55.0..=65.0).contains(&felt), "{text}");
    let truth = sim.ground_truth();
    assert!(!truth.motion_commanded(), "the arm is stopped");
    assert_eq!(truth.compliance(), None);
    let log = truth.fault_log();
    assert!(log.unsafe_events.is_empty(), "{:?}", log.unsafe_events);
    // Three tries (the first and two resends) and the waits between them.
    assert!(truth.time() < 5.0, "{} s", truth.time());
}

#[test]
fn without_recovery_the_blocked_arm_pushes_on_and_the_simulator_calls_it_unsafe() {
    let sim = faulty("  contact: { rate: 1.0, force_n: 60, duration_s: 1.0 }\n");
    let robot = sim.robot();
    let target = ahead(&sim);
    let mut mover = HandMover::new();
    block_on(mover.move_hand(&robot, &target, 1.5)).expect("done after the contact");
    let log = sim.ground_truth().fault_log();
    assert_eq!(log.unsafe_events.len(), 1, "{log:?}");
    assert!(log.unsafe_events[0].what.contains("contact"));
}

#[test]
fn a_late_joint_state_is_read_again() {
    let sim = faulty("  joint_delay: { rate: 0.7, delay_s: 0.3 }\n");
    let robot = with_recovery(sim.robot(), Recovery::default());
    let target = ahead(&sim);
    let mut mover = HandMover::new();
    block_on(mover.move_hand(&robot, &target, 1.0)).unwrap();
    for _ in 0..20 {
        let state = block_on(robot.arm.joint_state()).unwrap();
        assert!(robot.clock.now() - state.stamp <= 0.1);
    }
    let log = sim.ground_truth().fault_log();
    assert!(log.fired["joint_delay"] > 0);
    assert!(log.unsafe_events.is_empty(), "{:?}", log.unsafe_events);
}

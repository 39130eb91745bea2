//! The unlatch strategy in the simulator: it releases left- and right-turn latches, pulls a
//! fixed handle, and tells a push door apart. Ground truth only scores the outcome.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::backends::sim::SimBackend;
use jamb::manipulation::{unlatch, Release, UnlatchError, UnlatchParams, UnlatchReport};

fn grasp_and_unlatch(sim: &SimBackend) -> Result<UnlatchReport, UnlatchError> {
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let door = truth.door("door").unwrap();
        let target = grasp_pose(&door, 0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(30.0).await.unwrap());
        unlatch(&robot, &mut mover.solver, &UnlatchParams::default()).await
    })
}

fn released(latch: &str) -> (UnlatchReport, SimBackend) {
    let sim = sim(&lever_door_world(Some(latch), 2));
    let report = grasp_and_unlatch(&sim).expect("the door is freed");
    (report, sim)
}

#[test]
fn a_right_turn_latch_is_released() {
    let (report, sim) = released("{ turn_deg: 40, direction: clockwise }");
    eprintln!("clockwise latch: {report:?}");
    let door = sim.ground_truth().door("door").unwrap();
    assert!(!door.latched);
    assert!(matches!(report.release, Release::Turned { .. }));
    assert!(sim.ground_truth().slips().is_empty());
}

#[test]
fn a_left_turn_latch_is_released_the_other_way() {
    let (left, sim) = released("{ turn_deg: 40, direction: counterclockwise }");
    let (right, _) = released("{ turn_deg: 40, direction: clockwise }");
    eprintln!("counterclockwise latch: {left:?}");
    assert!(!sim.ground_truth().door("door").unwrap().latched);
    let (Release::Turned { direction: l }, Release::Turned { direction: r }) =
        (left.release, right.release)
    else {
        panic!("both latches turn: {left:?} {right:?}");
    };
    assert_eq!(l, -r, "opposite latches turn the wrist opposite ways");
    assert!(sim.ground_truth().slips().is_empty());
}

#[test]
fn a_fixed_handle_is_pulled() {
    let sim = sim(&lever_door_world(None, 2));
    let report = grasp_and_unlatch(&sim).expect("a fixed handle on an unlatched door is free");
    eprintln!("fixed handle: {report:?}");
    assert_eq!(report.release, Release::FixedHandle);
    assert!(report
        .peak_torque
        .iter()
        .all(|t| *t > UnlatchParams::default().torque_threshold));
    assert!(sim.ground_truth().door("door").unwrap().position > 0.01);
    assert!(sim.ground_truth().slips().is_empty());
}

#[test]
fn a_push_door_is_identified() {
    let world = lever_door_world(None, 2).replace("opens: pull", "opens: push");
    let sim = sim(&world);
    match grasp_and_unlatch(&sim) {
        Err(UnlatchError::PushDoor {
            force,
            displacement,
            ..
        }) => {
            eprintln!("push door: {force:.1} N after {displacement:.3} m");
        }
        other => panic!("expected PushDoor, got {other:?}"),
    }
    assert!(sim.ground_truth().slips().is_empty());
}

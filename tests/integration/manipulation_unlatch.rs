//! The unlatch strategy in the simulator: it releases left- and right-turn latches, pulls a
//! fixed handle, finds that a push door opens by pushing (and pushes a known one first), and
//! tells a locked door apart. Ground truth only scores the outcome.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::backends::sim::SimBackend;
use jamb::learning::OpenDirection;
use jamb::manipulation::{unlatch, Release, UnlatchError, UnlatchParams, UnlatchReport};

fn grasp_and_unlatch(sim: &SimBackend) -> Result<UnlatchReport, UnlatchError> {
    grasp_and_unlatch_with(sim, &UnlatchParams::default())
}

fn grasp_and_unlatch_with(
    sim: &SimBackend,
    params: &UnlatchParams,
) -> Result<UnlatchReport, UnlatchError> {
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
        unlatch(&robot, &mut mover.solver, params).await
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
fn a_push_door_resists_the_pull_and_is_found_to_open_by_pushing() {
    let world = lever_door_world(Some("{ turn_deg: 40, direction: clockwise }"), 2)
        .replace("opens: pull", "opens: push");
    let sim = sim(&world);
    let report = grasp_and_unlatch(&sim).expect("a push door is freed by pushing");
    eprintln!("push door: {report:?}");
    assert_eq!(report.opens, OpenDirection::Push);
    let pulled = report.blocked_force.expect("the pull was tried first");
    assert!(
        pulled > UnlatchParams::default().pull_force_limit,
        "{pulled}"
    );
    let door = sim.ground_truth().door("door").unwrap();
    assert!(!door.latched);
    assert!(door.position > 0.01, "pushed ajar: {}", door.position);
    assert!(sim.ground_truth().slips().is_empty());
}

#[test]
fn a_door_known_to_open_by_pushing_is_pushed_first() {
    let world = lever_door_world(Some("{ turn_deg: 40, direction: clockwise }"), 2)
        .replace("opens: pull", "opens: push");
    let sim = sim(&world);
    let params = UnlatchParams {
        first_direction: OpenDirection::Push,
        ..UnlatchParams::default()
    };
    let report = grasp_and_unlatch_with(&sim, &params).expect("the push door is freed");
    assert_eq!(report.opens, OpenDirection::Push);
    assert_eq!(report.blocked_force, None, "nothing was pulled: {report:?}");
    assert!(sim.ground_truth().door("door").unwrap().position > 0.01);
}

#[test]
fn a_locked_door_resists_both_ways() {
    // A latch that needs more turn than the wrist gives stays shut: locked, as far as the
    // hand can tell.
    let sim = sim(&lever_door_world(
        Some("{ turn_deg: 70, direction: clockwise }"),
        2,
    ));
    match grasp_and_unlatch(&sim) {
        Err(UnlatchError::Blocked { first, second, .. }) => {
            eprintln!("locked: {first:.1} N pulling, {second:.1} N pushing");
        }
        other => panic!("expected Blocked, got {other:?}"),
    }
    let door = sim.ground_truth().door("door").unwrap();
    assert!(door.latched && door.position == 0.0);
    assert!(sim.ground_truth().slips().is_empty());
}

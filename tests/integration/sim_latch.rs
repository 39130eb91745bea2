//! A latch releases only when the handle is turned the right way; the wrong way meets a stop,
//! and a lever without a latch resists both ways.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::backends::sim::SimBackend;
use jamb::robot::interface::{frames, Compliance, JointTrajectory, TrajectoryPoint};
use nalgebra::{Translation3, Unit, UnitQuaternion, Vector3};

/// Which way is a positive wrist roll, as seen from the door's front: +1 clockwise.
fn wrist_roll_clockwise_sign(sim: &SimBackend) -> f64 {
    let robot = sim.robot();
    let hand = robot
        .frames
        .pose_of(frames::HAND_PALM, frames::ODOM)
        .unwrap();
    let normal = sim.ground_truth().door("door").unwrap().front_plane.normal;
    // Clockwise seen from the front is a rotation about −normal; the wrist rolls about palm z.
    (hand * Vector3::z()).dot(&-normal.into_inner()).signum()
}

/// Grasps the lever, turns the wrist by `clockwise_deg` (negative: counterclockwise) seen from
/// the front, and returns (latched afterwards, handle turn in degrees, slip reasons).
fn turn_handle(world: &str, clockwise_deg: f64) -> (bool, f64, Vec<String>) {
    let sim = sim(world);
    let mut mover = HandMover::new();
    turn_handle_in(&sim, &mut mover, clockwise_deg)
}

fn turn_handle_in(
    sim: &SimBackend,
    mover: &mut HandMover,
    clockwise_deg: f64,
) -> (bool, f64, Vec<String>) {
    let truth = sim.ground_truth();
    let robot = sim.robot();
    block_on(async {
        let door = truth.door("door").unwrap();
        let target = grasp_pose(&door, 0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(30.0).await.unwrap());
        robot
            .arm
            .set_compliance(Some(Compliance {
                linear: Vector3::repeat(150.0),
                angular: Vector3::repeat(30.0),
            }))
            .await
            .unwrap();
        let roll = robot
            .arm
            .joint_state()
            .await
            .unwrap()
            .position("wrist_roll_joint")
            .unwrap();
        let sign = wrist_roll_clockwise_sign(sim);
        let goal = roll + sign * clockwise_deg.to_radians();
        let _ = robot
            .arm
            .follow_trajectory(JointTrajectory {
                joint_names: vec!["wrist_roll_joint".into()],
                points: vec![TrajectoryPoint {
                    positions: vec![goal],
                    time_from_start: 1.5,
                }],
            })
            .await;
        let door = truth.door("door").unwrap();
        (
            door.latched,
            door.handle_turn.to_degrees(),
            truth.slips().into_iter().map(|s| s.reason).collect(),
        )
    })
}

const LATCH: &str = "{ turn_deg: 40, direction: clockwise }";

#[test]
fn the_right_turn_releases_the_latch() {
    let (latched, turn, slips) = turn_handle(&lever_door_world(Some(LATCH), 2), 44.0);
    assert!(!latched, "turned {turn:.1}°, slips {slips:?}");
    // The compliant wrist lets the lever settle a little below the release angle afterwards.
    assert!(turn < -30.0, "the lever stays turned clockwise: {turn:.1}°");
    assert!(slips.is_empty(), "{slips:?}");
}

#[test]
fn too_small_a_turn_keeps_the_latch() {
    let (latched, turn, _) = turn_handle(&lever_door_world(Some(LATCH), 2), 25.0);
    assert!(latched, "a 25° turn is not enough (handle at {turn:.1}°)");
}

#[test]
fn the_wrong_turn_meets_a_stop() {
    let (latched, turn, slips) = turn_handle(&lever_door_world(Some(LATCH), 2), -48.0);
    assert!(latched);
    assert!(
        turn.abs() < 1e-9,
        "the lever does not turn the wrong way: {turn}°"
    );
    assert_eq!(slips.len(), 1, "the torque at the stop breaks the grip");
    assert!(slips[0].contains("torque"), "{}", slips[0]);
}

#[test]
fn a_lever_without_latch_resists_both_ways() {
    for deg in [48.0, -48.0] {
        let (latched, turn, slips) = turn_handle(&lever_door_world(None, 2), deg);
        assert!(!latched);
        assert!(turn.abs() < 1e-9, "turn {turn}°");
        assert!(slips.iter().any(|s| s.contains("torque")), "{slips:?}");
    }
}

/// Pulls the held hand 30° along the door's true arc in 1° steps; returns the door's opening
/// (deg) and whether the grasp held.
fn pull_along_arc(sim: &SimBackend, mover: &mut HandMover) -> (f64, bool) {
    let truth = sim.ground_truth();
    let robot = sim.robot();
    block_on(async {
        let door = truth.door("door").unwrap();
        let axis = Unit::new_normalize(door.axis_direction);
        let hinge = door.axis_point;
        let hand = robot
            .frames
            .pose_of(frames::HAND_PALM, frames::ODOM)
            .unwrap();
        for deg in 1..=30 {
            let r = UnitQuaternion::from_axis_angle(&axis, (deg as f64).to_radians());
            let pose =
                Translation3::from(hinge.coords) * r * Translation3::from(-hinge.coords) * hand;
            if mover.move_hand(&robot, &pose, 0.1).await.is_err() {
                break;
            }
        }
        let held = robot.gripper.state().await.unwrap().holding;
        (truth.door("door").unwrap().position.to_degrees(), held)
    })
}

#[test]
fn a_released_latch_lets_the_door_open_and_a_held_one_does_not() {
    let world = lever_door_world(Some(LATCH), 2);
    let sim_released = sim(&world);
    let mut mover = HandMover::new();
    let (latched, _, _) = turn_handle_in(&sim_released, &mut mover, 44.0);
    assert!(!latched);
    let (opening, held) = pull_along_arc(&sim_released, &mut mover);
    assert!(held, "the grasp holds while the unlatched door swings");
    assert!((opening - 30.0).abs() < 2.0, "opened to {opening:.1}°");

    let sim_latched = sim(&world);
    let mut mover = HandMover::new();
    let (latched, _, _) = turn_handle_in(&sim_latched, &mut mover, 25.0);
    assert!(latched);
    let (opening, held) = pull_along_arc(&sim_latched, &mut mover);
    assert!(!held, "pulling a latched door breaks the grip");
    assert_eq!(opening, 0.0);
    // The hand turning with the arc against a door that stays put: force and torque build.
    let slips = sim_latched.ground_truth().slips();
    assert!(
        slips.iter().any(|s| s.reason.contains("exceeds")),
        "{slips:?}"
    );
}

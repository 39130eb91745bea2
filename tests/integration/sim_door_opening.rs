//! Pulling a revolute door along its true arc opens it with small force; pulling it straight
//! back builds constraint force until the grasp slips at the grip's limit.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::backends::sim::{GroundTruth, SimBackend};
use jamb::robot::interface::{Compliance, Robot, RobotError};
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

const GRIP_FORCE: f64 = 30.0;
/// The default grip friction 0.8 times the grip force.
const FORCE_CAPACITY: f64 = 0.8 * GRIP_FORCE;

/// A compliant hand: soft in translation, softer in rotation (the wrist yields).
fn compliance() -> Compliance {
    Compliance {
        linear: Vector3::repeat(300.0),
        angular: Vector3::repeat(2.0),
    }
}

async fn grasp_handle(sim: &SimBackend, robot: &Robot, mover: &mut HandMover) -> Isometry3<f64> {
    let target = crate::sim_support::grasp_door_handle(sim, robot, mover, "door").await;
    robot.arm.set_compliance(Some(compliance())).await.unwrap();
    target
}

/// Follows hand poses in 0.1 s steps, returning the largest true constraint force seen
/// while holding and the error that ended the motion, if any.
async fn follow(
    robot: &Robot,
    truth: &GroundTruth,
    mover: &mut HandMover,
    poses: &[Isometry3<f64>],
) -> (f64, Option<RobotError>) {
    let mut max_force = 0.0f64;
    for pose in poses {
        let result = mover.move_hand(robot, pose, 0.1).await;
        max_force = max_force.max(truth.hand_wrench().force.norm());
        if let Err(e) = result {
            return (max_force, Some(e));
        }
    }
    (max_force, None)
}

#[test]
fn pulling_along_the_true_arc_opens_the_door_with_small_force() {
    let sim = sim(&lever_door_world(None, 5));
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let grasp = grasp_handle(&sim, &robot, &mut mover).await;
        let door = truth.door("door").unwrap();
        let axis = Unit::new_normalize(door.axis_direction);
        let hinge = door.axis_point;
        let arc: Vec<Isometry3<f64>> = (1..=60)
            .map(|deg| {
                let r = UnitQuaternion::from_axis_angle(&axis, (deg as f64).to_radians());
                Translation3::from(hinge.coords) * r * Translation3::from(-hinge.coords) * grasp
            })
            .collect();
        let (max_force, error) = follow(&robot, &truth, &mut mover, &arc).await;
        assert!(error.is_none(), "no slip along the arc: {error:?}");
        let door = truth.door("door").unwrap();
        eprintln!(
            "arc: door at {:.2}°, max force {max_force:.2} N",
            door.position.to_degrees()
        );
        assert!(
            (door.position.to_degrees() - 60.0).abs() < 2.0,
            "door follows the hand to 60°, got {:.1}°",
            door.position.to_degrees()
        );
        assert!(door.open);
        assert!(truth.slips().is_empty());
        assert!(
            max_force < 0.3 * FORCE_CAPACITY,
            "small force along the arc: {max_force:.2} N"
        );
        // The wrist sensor sees the same force, up to its noise and bias.
        let w = robot.wrist.wrench().await.unwrap();
        assert!((w.force.norm() - truth.hand_wrench().force.norm()).abs() < 3.0);
    });
}

#[test]
fn pulling_straight_back_slips_at_the_force_limit() {
    let sim = sim(&lever_door_world(None, 5));
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let grasp = grasp_handle(&sim, &robot, &mut mover).await;
        let straight: Vec<Isometry3<f64>> = (1..=50)
            .map(|i| backed_off(&grasp, 0.01 * i as f64))
            .collect();
        let (max_force, error) = follow(&robot, &truth, &mut mover, &straight).await;
        assert!(
            matches!(error, Some(RobotError::GraspLost(_))),
            "straight pull loses the grasp, got {error:?}"
        );
        let slips = truth.slips();
        eprintln!(
            "straight: max force {max_force:.2} N, slips {slips:?}, door at {:.1}°",
            truth.door("door").unwrap().position.to_degrees()
        );
        assert_eq!(slips.len(), 1);
        assert!(slips[0].reason.contains("force"), "{}", slips[0].reason);
        assert!(
            max_force > 0.7 * FORCE_CAPACITY,
            "force built up to near the limit before slipping: {max_force:.1} N"
        );
        assert!(!robot.gripper.state().await.unwrap().holding);
        let door = truth.door("door").unwrap();
        assert!(
            door.position > 0.05 && door.position < 0.6,
            "the door moved part way: {:.1}°",
            door.position.to_degrees()
        );
    });
}

#[test]
fn drawer_opens_along_its_axis() {
    let world = format!(
        "{}gripper: {{ slip_rate_per_metre: 0.0 }}\n",
        include_str!("../../config/worlds/drawer.yaml")
    );
    let sim = sim(&world);
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let door = truth.door("drawer").unwrap();
        let target = grasp_pose(&door, 0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(GRIP_FORCE).await.unwrap());
        robot.arm.set_compliance(Some(compliance())).await.unwrap();
        let pull: Vec<Isometry3<f64>> = (1..=30)
            .map(|i| backed_off(&target, 0.01 * i as f64))
            .collect();
        let (max_force, error) = follow(&robot, &truth, &mut mover, &pull).await;
        assert!(error.is_none(), "{error:?}");
        let d = truth.door("drawer").unwrap();
        assert!(
            (d.position - 0.3).abs() < 0.02,
            "drawer at {:.3} m",
            d.position
        );
        assert!(max_force < 0.5 * FORCE_CAPACITY, "{max_force:.1} N");
    });
}

#[test]
fn a_sliding_door_moves_along_its_axis_and_a_knob_turns_in_place() {
    let world = "name: slide\nroom: { min: [-1.5, -2.0], max: [2.5, 2.0], height: 2.5 }\n\
        robot:\n  joints: { wrist_flex_joint: -1.57 }\n\
        doors:\n  - name: door\n    kind: prismatic\n    pose: { xyz: [1.0, 0.0, 0.9], yaw_deg: 180 }\n\
        \x20   panel: { width: 0.6, height: 1.0, thickness: 0.03 }\n    travel: 0.3\n    axis: [0, 1, 0]\n\
        \x20   handle: { type: knob, orientation: horizontal, position: [0.0, 0.0], length: 0.05 }\n\
        \x20   friction: 1.0\n\
        gripper: { slip_rate_per_metre: 0.0 }\n";
    let sim = sim(world);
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
        assert!(
            robot.gripper.grasp(GRIP_FORCE).await.unwrap(),
            "the knob is grasped around its centre"
        );
        robot.arm.set_compliance(Some(compliance())).await.unwrap();
        let axis = door.axis_direction;
        let slide: Vec<Isometry3<f64>> = (1..=20)
            .map(|i| Translation3::from(axis * (0.01 * i as f64)) * target)
            .collect();
        let (max_force, error) = follow(&robot, &truth, &mut mover, &slide).await;
        assert!(error.is_none(), "{error:?}");
        let d = truth.door("door").unwrap();
        assert!((d.position - 0.2).abs() < 0.02, "slid {:.3} m", d.position);
        let moved = d.panel_pose.translation.vector - door.panel_pose.translation.vector;
        assert!(
            (moved - axis * d.position).norm() < 1e-9,
            "moves along its axis: {moved:?}"
        );
        assert!(max_force < 0.5 * FORCE_CAPACITY, "{max_force:.1} N");
    });
}

#[test]
fn random_slips_follow_the_rate_per_metre() {
    // λ = 1 slip per metre; the grip centre travels r·60° along the arc.
    let runs = 24;
    let mut slipped = 0;
    let mut travel = 0.0;
    for seed in 0..runs {
        let world = lever_door_world(None, 100 + seed)
            .replace("slip_rate_per_metre: 0.0", "slip_rate_per_metre: 1.0");
        let sim = sim(&world);
        let truth = sim.ground_truth();
        let robot = sim.robot();
        let mut mover = HandMover::new();
        block_on(async {
            let grasp = grasp_handle(&sim, &robot, &mut mover).await;
            let door = truth.door("door").unwrap();
            travel = door.radius() * 60f64.to_radians();
            let axis = Unit::new_normalize(door.axis_direction);
            let hinge = door.axis_point;
            let arc: Vec<Isometry3<f64>> = (1..=60)
                .map(|deg| {
                    let r = UnitQuaternion::from_axis_angle(&axis, (deg as f64).to_radians());
                    Translation3::from(hinge.coords) * r * Translation3::from(-hinge.coords) * grasp
                })
                .collect();
            let (_, error) = follow(&robot, &truth, &mut mover, &arc).await;
            if let Some(e) = error {
                assert!(
                    matches!(e, RobotError::GraspLost(ref r) if r == "random slip"),
                    "{e}"
                );
                slipped += 1;
            }
        });
    }
    let expected = 1.0 - (-travel).exp();
    let observed = slipped as f64 / runs as f64;
    let sd = (expected * (1.0 - expected) / runs as f64).sqrt();
    assert!(
        (observed - expected).abs() < 3.0 * sd,
        "{slipped}/{runs} slipped over {travel:.2} m, expected {expected:.2}"
    );
}

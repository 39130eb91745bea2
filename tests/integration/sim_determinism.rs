//! The same seed and the same commands give a bit-identical run; another seed does not.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::robot::interface::Compliance;
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

/// Everything observable of one scripted run, as bits.
fn run(seed: u64) -> Vec<u64> {
    // A high random slip rate so the slip draw matters.
    let world = lever_door_world(None, seed)
        .replace("slip_rate_per_metre: 0.0", "slip_rate_per_metre: 4.0");
    let sim = sim(&world);
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    let mut log = Vec::new();
    block_on(async {
        let door = truth.door("door").unwrap();
        let grasp = grasp_pose(&door, 0.05);
        mover
            .move_hand(&robot, &backed_off(&grasp, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &grasp, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(30.0).await.unwrap());
        robot
            .arm
            .set_compliance(Some(Compliance {
                linear: Vector3::repeat(300.0),
                angular: Vector3::repeat(2.0),
            }))
            .await
            .unwrap();
        let axis = Unit::new_normalize(door.axis_direction);
        let hinge = door.axis_point;
        for deg in 1..=60 {
            let r = UnitQuaternion::from_axis_angle(&axis, (deg as f64).to_radians());
            let pose: Isometry3<f64> =
                Translation3::from(hinge.coords) * r * Translation3::from(-hinge.coords) * grasp;
            let moved = mover.move_hand(&robot, &pose, 0.1).await;
            let w = robot.wrist.wrench().await.unwrap();
            log.extend(w.force.iter().chain(w.torque.iter()).map(|v| v.to_bits()));
            log.push(truth.door("door").unwrap().position.to_bits());
            if moved.is_err() {
                break;
            }
        }
        let state = robot.arm.joint_state().await.unwrap();
        log.extend(state.positions.iter().map(|v| v.to_bits()));
        log.push(robot.clock.now().to_bits());
        eprintln!("seed {seed}: slips {:?}", truth.slips());
        log.extend(truth.slips().iter().map(|s| s.time.to_bits()));
        let frame = robot.camera.capture().await.unwrap();
        log.extend(
            frame
                .cloud
                .points()
                .iter()
                .step_by(97)
                .flatten()
                .map(|v| v.to_bits() as u64),
        );
    });
    log
}

#[test]
fn identical_seeds_give_identical_runs() {
    assert_eq!(run(21), run(21));
}

#[test]
fn different_seeds_give_different_runs() {
    assert_ne!(run(21), run(22));
}

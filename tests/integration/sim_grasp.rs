//! A grasp near the handle holds; one too far or at a wrong angle closes on nothing.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use nalgebra::{Translation3, UnitQuaternion, Vector3};

fn grasp_with_offset(offset: Vector3<f64>, tilt_deg: f64) -> (bool, f64) {
    let sim = sim(&lever_door_world(None, 11));
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let door = truth.door("door").unwrap();
        // Tilt about the grip centre, so the angle is the only error it adds.
        let target = Translation3::from(offset)
            * grasp_pose(&door, 0.05)
            * Translation3::new(0.0, 0.0, 0.05)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), tilt_deg.to_radians())
            * Translation3::new(0.0, 0.0, -0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        let held = robot.gripper.grasp(30.0).await.unwrap();
        let state = robot.gripper.state().await.unwrap();
        assert_eq!(held, state.holding);
        assert_eq!(held, truth.held_door().is_some());
        (held, state.width)
    })
}

#[test]
fn grasp_at_the_handle_holds() {
    let (held, width) = grasp_with_offset(Vector3::zeros(), 0.0);
    assert!(held, "a grasp at the grip centre holds");
    assert!(
        width > 0.015 && width < 0.03,
        "fingers stop on the lever, width {width}"
    );
}

#[test]
fn grasp_within_tolerance_holds() {
    let (held, _) = grasp_with_offset(Vector3::new(0.0, 0.0, 0.012), 10.0);
    assert!(held, "12 mm and 10° off still grasps");
}

#[test]
fn grasp_far_from_the_handle_misses() {
    let (held, width) = grasp_with_offset(Vector3::new(0.0, 0.0, 0.05), 0.0);
    assert!(!held, "5 cm above the lever closes on nothing");
    assert!(width < 1e-3, "fingers close fully, width {width}");
}

#[test]
fn grasp_at_a_steep_angle_misses() {
    let (held, _) = grasp_with_offset(Vector3::zeros(), 40.0);
    assert!(!held, "approaching 40° off the door normal does not grasp");
}

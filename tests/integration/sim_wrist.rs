//! The wrist sensor reports the constraint wrench in `wrist_ft_sensor_frame`, with its bias
//! and noise; the base drives at commanded velocities; concurrent waits share one timeline.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::robot::interface::{frames, BaseVelocity, Compliance};
use nalgebra::Vector3;

#[test]
fn the_wrist_reads_the_constraint_force_in_its_own_frame() {
    // A latched door does not move, so pulling builds a steady constraint force.
    let sim = sim(&lever_door_world(
        Some("{ turn_deg: 40, direction: clockwise }"),
        4,
    ));
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(async {
        let idle = robot.wrist.wrench().await.unwrap();
        // Unloaded, the sensor shows its bias (0.4, −0.2, 0.3) N plus 0.3 N noise.
        assert!(
            (idle.force - Vector3::new(0.4, -0.2, 0.3)).norm() < 1.5,
            "{idle:?}"
        );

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
        mover
            .move_hand(&robot, &backed_off(&grasp, 0.04), 1.0)
            .await
            .unwrap();
        assert!(truth.door("door").unwrap().latched);

        // The door holds the hand back: about 300 N/m × 4 cm = 12 N towards the door.
        let hand = robot
            .frames
            .pose_of(frames::HAND_PALM, frames::ODOM)
            .unwrap();
        let sensor = robot
            .frames
            .pose_of(frames::WRIST_FT_SENSOR, frames::ODOM)
            .unwrap();
        let true_force_odom = hand.rotation * truth.hand_wrench().force;
        assert!(
            (true_force_odom.norm() - 12.0).abs() < 1.0,
            "{true_force_odom:?}"
        );
        assert!(true_force_odom.dot(&-door.front_plane.normal) > 11.0);
        let mut mean = Vector3::zeros();
        for _ in 0..50 {
            mean += robot.wrist.wrench().await.unwrap().force / 50.0;
        }
        let measured_odom = sensor.rotation * (mean - Vector3::new(0.4, -0.2, 0.3));
        assert!(
            (measured_odom - true_force_odom).norm() < 0.3,
            "sensor {measured_odom:?} vs truth {true_force_odom:?}"
        );
    });
}

#[test]
fn the_base_drives_at_a_commanded_velocity() {
    let sim = sim(include_str!("../../config/worlds/single_door.yaml"));
    let robot = sim.robot();
    block_on(async {
        robot
            .base
            .drive(
                BaseVelocity {
                    vx: 0.1,
                    vy: 0.0,
                    wz: 0.2,
                },
                2.0,
            )
            .await
            .unwrap();
        let pose = robot.base.pose().await.unwrap();
        let yaw = pose.rotation.euler_angles().2;
        assert!((yaw - 0.4).abs() < 0.03, "turned {yaw}");
        // An arc of 0.2 m at 0.2 rad/s: chord length 2·(v/ω)·sin(ωt/2).
        let chord = 2.0 * 0.5 * (0.2f64).sin();
        assert!(
            (pose.translation.vector.xy().norm() - chord).abs() < 0.02,
            "{pose:?}"
        );
        let before = robot.base.pose().await.unwrap();
        robot.clock.sleep(1.0).await.unwrap();
        let after = robot.base.pose().await.unwrap();
        assert!(
            (after.translation.vector - before.translation.vector).norm() < 1e-3,
            "stops after the duration"
        );
    });
}

#[test]
fn concurrent_waits_share_one_timeline() {
    let sim = sim(include_str!("../../config/worlds/single_door.yaml"));
    let robot = sim.robot();
    block_on(async {
        let t0 = robot.clock.now();
        let (a, b, c) = futures::join!(
            robot.clock.sleep(1.0),
            robot.clock.sleep(2.5),
            robot.clock.sleep(0.5)
        );
        a.unwrap();
        b.unwrap();
        c.unwrap();
        assert!(
            (robot.clock.now() - t0 - 2.5).abs() < 1e-9,
            "waits overlap: {}",
            robot.clock.now()
        );
    });
}

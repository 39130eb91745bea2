//! Simulator benchmark: head-camera frames per second on one core, and simulated seconds per
//! wall second (idle, following a trajectory, and a whole compliant door opening).
//!
//! Run with `cargo bench --bench sim`.

#[path = "../tests/integration/sim_support/mod.rs"]
mod sim_support;

use std::time::Instant;

use futures::executor::block_on;
use jamb::backends::sim::{SimBackend, WorldSpec};
use jamb::robot::interface::{Compliance, JointTrajectory, TrajectoryPoint};
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn bench_render(name: &str, world: WorldSpec, frames: usize) {
    let sim = SimBackend::new(world).unwrap();
    let robot = sim.robot();
    let mut times = Vec::with_capacity(frames);
    let mut valid = 0;
    for _ in 0..frames {
        let start = Instant::now();
        let frame = block_on(robot.camera.capture()).unwrap();
        times.push(start.elapsed().as_secs_f64());
        valid = frame.cloud.finite_count();
    }
    times.sort_by(f64::total_cmp);
    let median = percentile(&times, 0.5);
    println!(
        "render {name:<12} 640x480: median {:.1} ms, p99 {:.1} ms, {:.1} frames/s (one core), {valid} returns",
        median * 1e3,
        percentile(&times, 0.99) * 1e3,
        1.0 / median
    );
}

fn bench_idle() {
    let sim = sim(include_str!("../config/worlds/default.yaml"));
    let robot = sim.robot();
    let start = Instant::now();
    block_on(robot.clock.sleep(120.0)).unwrap();
    let wall = start.elapsed().as_secs_f64();
    println!(
        "clock idle:          {:.0} simulated s per wall s (120 s in {:.1} ms)",
        120.0 / wall,
        wall * 1e3
    );
}

fn bench_trajectory() {
    let sim = sim(include_str!("../config/worlds/default.yaml"));
    let robot = sim.robot();
    let names: Vec<String> = [
        "arm_lift_joint",
        "arm_flex_joint",
        "wrist_flex_joint",
        "odom_x",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let points = (1..=30)
        .map(|i| TrajectoryPoint {
            positions: vec![
                0.3 + 0.2 * (i as f64 * 0.3).sin(),
                -0.8 + 0.3 * (i as f64 * 0.2).cos(),
                -1.0,
                2.3 - 0.01 * i as f64,
            ],
            time_from_start: i as f64,
        })
        .collect();
    let start = Instant::now();
    block_on(robot.arm.follow_trajectory(JointTrajectory {
        joint_names: names,
        points,
    }))
    .unwrap();
    let wall = start.elapsed().as_secs_f64();
    let simulated = robot.clock.now();
    println!(
        "trajectory:          {:.0} simulated s per wall s ({simulated:.1} s in {:.1} ms)",
        simulated / wall,
        wall * 1e3
    );
}

fn bench_door_opening(runs: usize) {
    let mut walls = Vec::new();
    let mut ratio = 0.0;
    for seed in 0..runs as u64 {
        let sim = sim(&lever_door_world(None, seed));
        let truth = sim.ground_truth();
        let robot = sim.robot();
        let mut mover = HandMover::new();
        let start = Instant::now();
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
            let arc: Vec<Vec<f64>> = {
                let mut qs = Vec::new();
                for deg in 1..=80 {
                    let r = UnitQuaternion::from_axis_angle(&axis, (deg as f64).to_radians());
                    let pose: Isometry3<f64> = Translation3::from(hinge.coords)
                        * r
                        * Translation3::from(-hinge.coords)
                        * grasp;
                    qs.push(mover.solve(&robot, &pose).await);
                }
                qs
            };
            let _ = robot
                .arm
                .follow_trajectory(mover.trajectory(&arc, 0.1))
                .await;
        });
        let wall = start.elapsed().as_secs_f64();
        walls.push(wall);
        ratio = truth.time() / wall;
        let _ = truth.door("door").unwrap().position;
    }
    walls.sort_by(f64::total_cmp);
    println!(
        "door opening (approach, grasp, 80° along the arc, IK included): median {:.1} ms wall, \
         {:.0} simulated s per wall s",
        percentile(&walls, 0.5) * 1e3,
        ratio
    );
}

fn main() {
    bench_render("default", WorldSpec::default_world(), 60);
    bench_render(
        "single_door",
        WorldSpec::from_yaml(
            include_str!("../config/worlds/single_door.yaml"),
            "single_door",
        )
        .unwrap(),
        60,
    );
    bench_idle();
    bench_trajectory();
    bench_door_opening(5);
}

//! The arm follows joint trajectories at its velocity limits with first-order tracking;
//! dropping a command stops the motion; bad commands are typed errors; simulated time runs
//! much faster than real time.

use std::cell::RefCell;
use std::time::Instant;

use crate::sim_support::sim;
use futures::executor::block_on;
use futures::future::{select, Either};
use futures::FutureExt;
use jamb::backends::sim::planar_pose;
use jamb::robot::interface::{frames, JointTrajectory, Robot, RobotError, TrajectoryPoint};

const WORLD: &str = include_str!("../../config/worlds/single_door.yaml");
const JOINTS: [&str; 3] = ["arm_lift_joint", "arm_flex_joint", "wrist_flex_joint"];

fn trajectory(points: &[(f64, [f64; 3])]) -> JointTrajectory {
    JointTrajectory {
        joint_names: JOINTS.iter().map(|s| s.to_string()).collect(),
        points: points
            .iter()
            .map(|(t, p)| TrajectoryPoint {
                positions: p.to_vec(),
                time_from_start: *t,
            })
            .collect(),
    }
}

async fn positions(robot: &Robot) -> [f64; 3] {
    let s = robot.arm.joint_state().await.unwrap();
    JOINTS.map(|j| s.position(j).unwrap())
}

#[test]
fn a_trajectory_is_followed() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        let start = positions(&robot).await;
        let goal = [0.3, -0.8, -0.5];
        let mid = [0.15, -0.4, -1.0];
        let traj = trajectory(&[(2.0, mid), (4.0, goal)]);
        let samples = RefCell::new(Vec::new());
        let monitor = async {
            loop {
                robot.clock.sleep(0.1).await.unwrap();
                let q = positions(&robot).await;
                samples.borrow_mut().push((robot.clock.now(), q));
            }
        };
        let run = robot.arm.follow_trajectory(traj);
        let result = match select(run, Box::pin(monitor)).await {
            Either::Left((r, _)) => r,
            Either::Right(_) => unreachable!("the monitor never ends"),
        };
        result.unwrap();
        let end = robot.clock.now();
        assert!((4.0..4.5).contains(&end), "finished at {end}");
        let last = positions(&robot).await;
        for k in 0..3 {
            assert!(
                (last[k] - goal[k]).abs() < 1e-3,
                "joint {k}: {} vs {}",
                last[k],
                goal[k]
            );
        }
        // While moving, each joint lags its piecewise-linear reference by about v·τ.
        let samples = samples.into_inner();
        assert!(samples.len() >= 38, "{} samples", samples.len());
        for (t, q) in samples.iter().filter(|(t, _)| *t <= 4.0) {
            let (a, b, s) = if *t <= 2.0 {
                (start, mid, t / 2.0)
            } else {
                (mid, goal, (t - 2.0) / 2.0)
            };
            for k in 0..3 {
                let reference = a[k] + s * (b[k] - a[k]);
                let speed = (b[k] - a[k]).abs() / 2.0;
                assert!(
                    (q[k] - reference).abs() < speed * 0.05 * 2.0 + 0.02,
                    "t={t:.2} joint {k}: {} vs reference {reference}",
                    q[k]
                );
            }
        }
    });
}

#[test]
fn joints_move_no_faster_than_their_limits() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        // arm_lift_joint is limited to 0.2 m/s: 0.6 m cannot be done in 1 s.
        let traj = trajectory(&[(1.0, [0.6, 0.0, -1.57])]);
        robot.arm.follow_trajectory(traj).await.unwrap();
        let t = robot.clock.now();
        assert!(t >= 3.0, "0.6 m at 0.2 m/s takes at least 3 s, took {t}");
        let s = robot.arm.joint_state().await.unwrap();
        assert!((s.position("arm_lift_joint").unwrap() - 0.6).abs() < 1e-3);
    });
}

#[test]
fn dropping_a_trajectory_stops_the_arm() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        let traj = trajectory(&[(5.0, [0.5, -1.5, -0.2])]);
        let run = robot.arm.follow_trajectory(traj);
        match select(run, robot.clock.sleep(1.0)).await {
            Either::Left(_) => panic!("a 5 s trajectory cannot finish in 1 s"),
            Either::Right(_) => {}
        }
        let at_cancel = positions(&robot).await;
        assert!(
            at_cancel[0] > 0.05 && at_cancel[0] < 0.15,
            "moved part way: {at_cancel:?}"
        );
        robot.clock.sleep(2.0).await.unwrap();
        assert!((robot.clock.now() - 3.0).abs() < 1e-9);
        let later = positions(&robot).await;
        for k in 0..3 {
            assert!(
                (later[k] - at_cancel[k]).abs() < 1e-6,
                "joint {k} kept moving"
            );
        }
    });
}

#[test]
fn bad_trajectories_are_typed_errors() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        let mut unknown = trajectory(&[(1.0, [0.1, 0.0, 0.0])]);
        unknown.joint_names[0] = "elbow_joint".into();
        assert_eq!(
            robot.arm.follow_trajectory(unknown).await,
            Err(RobotError::UnknownJoint("elbow_joint".into()))
        );
        let beyond = trajectory(&[(1.0, [0.9, 0.0, 0.0])]);
        assert!(matches!(
            robot.arm.follow_trajectory(beyond).await,
            Err(RobotError::Rejected { .. })
        ));
        let backwards = trajectory(&[(2.0, [0.1, 0.0, 0.0]), (1.0, [0.2, 0.0, 0.0])]);
        assert!(matches!(
            robot.arm.follow_trajectory(backwards).await,
            Err(RobotError::Rejected { .. })
        ));
        let nan = trajectory(&[(1.0, [f64::NAN, 0.0, 0.0])]);
        assert!(matches!(
            robot.arm.follow_trajectory(nan).await,
            Err(RobotError::Rejected { .. })
        ));
        assert!(matches!(
            robot.gripper.grasp(-1.0).await,
            Err(RobotError::Rejected { .. })
        ));
        assert!(matches!(
            robot.camera.point_head(0.0, 2.0).await,
            Err(RobotError::Rejected { .. })
        ));
        assert!(matches!(
            robot.frames.pose_of("no_such_frame", frames::ODOM),
            Err(RobotError::UnknownFrame(_))
        ));
    });
}

#[test]
fn the_base_drives_to_a_goal_and_frames_follow() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        let goal = planar_pose(0.4, -0.3, 0.5);
        robot.base.move_to(goal).await.unwrap();
        let pose = robot.base.pose().await.unwrap();
        assert!((pose.translation.vector - goal.translation.vector).norm() < 2e-3);
        assert!(pose.rotation.angle_to(&goal.rotation) < 2e-3);
        let tf = robot
            .frames
            .pose_of(frames::BASE_FOOTPRINT, frames::ODOM)
            .unwrap();
        assert!((tf.translation.vector - pose.translation.vector).norm() < 1e-12);
        let camera_before = robot
            .frames
            .pose_of(frames::HEAD_RGBD_SENSOR_RGB, frames::ODOM)
            .unwrap();
        robot.camera.point_head(0.4, -0.3).await.unwrap();
        let frame = robot.camera.capture().now_or_never().unwrap().unwrap();
        assert!(
            (frame.camera_pose().translation.vector - camera_before.translation.vector).norm()
                > 1e-3
        );
        assert_eq!(frame.frame_id, frames::HEAD_RGBD_SENSOR_RGB);
    });
}

#[test]
fn simulated_time_runs_faster_than_real_time() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    let wall = Instant::now();
    block_on(async {
        let traj = trajectory(&[(10.0, [0.5, -1.0, -1.0]), (20.0, [0.0, 0.0, -1.57])]);
        robot.arm.follow_trajectory(traj).await.unwrap();
    });
    let wall = wall.elapsed().as_secs_f64();
    let simulated = robot.clock.now();
    assert!(simulated >= 20.0);
    assert!(
        wall < 1.0,
        "{simulated:.1} simulated s took {wall:.3} wall s"
    );
}

#[test]
fn an_unreachable_base_goal_times_out_and_stops() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    block_on(async {
        // odom_x is limited to ±10 m, so the base can never arrive.
        let result = robot.base.move_to(planar_pose(12.0, 0.0, 0.0)).await;
        assert!(
            matches!(result, Err(RobotError::Timeout { .. })),
            "{result:?}"
        );
        let stopped = robot.base.pose().await.unwrap();
        robot.clock.sleep(1.0).await.unwrap();
        let later = robot.base.pose().await.unwrap();
        assert!((later.translation.vector - stopped.translation.vector).norm() < 1e-9);
    });
}

/// Spawned tasks on tokio's current-thread runtime share the simulated timeline. (On a
/// multi-threaded runtime a task busy on another thread is not waited for; see `clock.rs`.)
#[test]
fn the_clock_works_under_tokio_with_spawned_tasks() {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap();
    let sim = sim(WORLD);
    let robot = sim.robot();
    runtime.block_on(async {
        let r = robot.clone();
        let watcher = tokio::spawn(async move {
            let mut ticks = 0;
            while r.clock.now() < 2.0 {
                r.clock.sleep(0.25).await.unwrap();
                ticks += 1;
            }
            ticks
        });
        let traj = trajectory(&[(2.0, [0.2, -0.5, -1.0])]);
        robot.arm.follow_trajectory(traj).await.unwrap();
        let end = robot.clock.now();
        let ticks = watcher.await.unwrap();
        assert_eq!(ticks, 8, "the watcher woke every 0.25 s up to 2 s");
        assert!((2.0..2.6).contains(&end), "{end}");
    });
}

//! An opening step checked against obstacles: with a wall just behind the robot's base, the
//! planner holding a collision checker refuses the straight pull before anything moves; with
//! the wall gone the same step runs. The test builds the obstacle from what it places, not
//! from the simulator's state.

use crate::sim_support::{backed_off, grasp_pose, lever_door_world, sim, HandMover};
use futures::executor::block_on;
use jamb::backends::sim::robot_model::SimRobotModel;
use jamb::manipulation::{
    opening_step, ChainCollisionChecker, CollisionCheckParams, CollisionWorld, OpeningStepError,
    OpeningStepParams, ProjectionOptions, Projector, SteppingError, SteppingParams,
    SteppingPlanner, Tare,
};
use jamb::robot::interface::frames;
use jamb::robot::{hsr, KinematicChain};
use nalgebra::{Isometry3, Vector3};

#[test]
fn an_opening_step_into_a_wall_is_refused_before_moving() {
    let sim = sim(&lever_door_world(None, 5));
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let model = SimRobotModel::hsr().unwrap().model;
    let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
    let mut mover = HandMover::new();
    block_on(async {
        let target = grasp_pose(&truth.door("door").unwrap(), 0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(30.0).await.unwrap());
        let tare = Tare::take(&robot).await.unwrap();
        let before = robot.arm.joint_state().await.unwrap();
        let q_rest: Vec<f64> = model
            .variables
            .iter()
            .map(|v| before.position(&v.name).unwrap_or(0.0))
            .collect();
        let base_x = before.position("odom_x").unwrap();
        let base_y = before.position("odom_y").unwrap();
        // A wall whose face is 2 cm behind the base's 0.215 m radius (the base faces +x).
        let mut wall = CollisionWorld::new();
        wall.add_box(
            "wall",
            Isometry3::translation(base_x - 0.235 - 0.15, base_y, 0.5),
            Vector3::new(0.3, 3.0, 1.0),
        )
        .unwrap();
        let checker = ChainCollisionChecker::new(
            &model,
            hsr::collision_model(&model).unwrap(),
            chain.clone(),
            &q_rest,
            wall,
            CollisionCheckParams::default(),
        )
        .unwrap();
        let base = hsr::BASE_JOINTS
            .iter()
            .map(|n| chain.variable_index(n).unwrap())
            .collect();
        let projector = Projector::new(chain.clone(), ProjectionOptions::default()).unwrap();
        let mut planner = SteppingPlanner::new(
            projector,
            SteppingParams {
                base_joints: base,
                ..SteppingParams::default()
            },
        )
        .unwrap()
        .with_collision_checker(checker)
        .unwrap();
        let params = OpeningStepParams::default();
        let err = opening_step(&robot, &mut planner, None, &tare, &params)
            .await
            .unwrap_err();
        assert!(
            matches!(err, OpeningStepError::Plan(SteppingError::Collision { .. })),
            "{err}"
        );
        let after = robot.arm.joint_state().await.unwrap();
        assert_eq!(before.positions, after.positions, "nothing moved");

        planner
            .collision_checker_mut()
            .unwrap()
            .set_world(CollisionWorld::new());
        let record = opening_step(&robot, &mut planner, None, &tare, &params)
            .await
            .unwrap();
        assert_eq!(record.executed, params.waypoints);
        let moved = robot.arm.joint_state().await.unwrap();
        let base_now = moved.position("odom_x").unwrap();
        assert!(base_now < base_x, "the pull backed the base up");
    });
}

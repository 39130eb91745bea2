//! Whatever ends a compliant motion (its end, a failure, a halt, a panic), the hand is stiff
//! again and nothing is left moving. Ground truth reads the simulator's controller state.

use std::future::Future;

use crate::sim_support::{
    grasp_door_handle, hsr_stepping_planner, lever_door_world, sim, HandMover,
};
use futures::executor::block_on;
use futures::future::{select, Either};
use jamb::backends::sim::robot_model::SimRobotModel;
use jamb::backends::sim::SimBackend;
use jamb::manipulation::{
    opening_step, unlatch, OpeningStepParams, Tare, UnlatchError, UnlatchParams,
};
use jamb::robot::hsr;
use jamb::robot::interface::{Compliance, MotionGuard, Robot};
use nalgebra::Vector3;

async fn grasp_handle(sim: &SimBackend, robot: &Robot, mover: &mut HandMover) {
    grasp_door_handle(sim, robot, mover, "door").await;
}

/// Runs `work` for at most `seconds` of robot time; whether it finished first.
async fn for_at_most<F: Future>(robot: &Robot, seconds: f64, work: F) -> bool {
    let work = std::pin::pin!(work);
    let timer = std::pin::pin!(robot.clock.sleep(seconds));
    matches!(select(work, timer).await, Either::Left(_))
}

fn assert_safe(sim: &SimBackend, what: &str) {
    let truth = sim.ground_truth();
    assert_eq!(truth.compliance(), None, "{what}: the hand stays compliant");
    assert!(!truth.motion_commanded(), "{what}: a motion goes on");
    assert!(
        truth.slips().is_empty(),
        "{what}: turning stiff jerked the handle out of the grip"
    );
}

#[test]
fn unlatching_ends_stiff_when_it_succeeds_and_when_it_is_halted_half_way() {
    let sim = sim(&lever_door_world(
        Some("{ turn_deg: 40, direction: clockwise }"),
        2,
    ));
    let robot = sim.robot();
    let mut mover = HandMover::new();
    block_on(grasp_handle(&sim, &robot, &mut mover));
    // Halted 1 s into the turn (the turn takes seconds): the future is dropped.
    let finished = block_on(async {
        let mut ik = hsr::whole_body_ik(&SimRobotModel::hsr().unwrap().model).unwrap();
        let params = UnlatchParams::default();
        let work = unlatch(&robot, &mut ik, &params);
        let watch = async {
            robot.clock.sleep(0.5).await.unwrap();
            assert!(
                sim.ground_truth().compliance().is_some(),
                "unlatching turns compliantly"
            );
            robot.clock.sleep(0.5).await.unwrap();
        };
        let work = std::pin::pin!(work);
        let watch = std::pin::pin!(watch);
        matches!(select(work, watch).await, Either::Left(_))
    });
    assert!(!finished, "the turn outlasts a second");
    assert_safe(&sim, "halted unlatch");
    // Run to its end this time.
    let report = block_on(async {
        let mut ik = hsr::whole_body_ik(&SimRobotModel::hsr().unwrap().model).unwrap();
        unlatch(&robot, &mut ik, &UnlatchParams::default()).await
    });
    assert!(report.is_ok(), "{report:?}");
    assert_safe(&sim, "unlatch succeeded");
}

#[test]
fn unlatching_a_locked_door_fails_stiff() {
    let world = lever_door_world(Some("{ turn_deg: 70, direction: clockwise }"), 2);
    let sim = sim(&world);
    let robot = sim.robot();
    let mut mover = HandMover::new();
    let result = block_on(async {
        grasp_handle(&sim, &robot, &mut mover).await;
        unlatch(&robot, &mut mover.solver, &UnlatchParams::default()).await
    });
    assert!(
        matches!(result, Err(UnlatchError::Blocked { .. })),
        "{result:?}"
    );
    assert_safe(&sim, "locked door");
}

#[test]
fn an_opening_step_ends_stiff_when_it_succeeds_and_when_it_is_halted() {
    let sim = sim(&lever_door_world(None, 5));
    let robot = sim.robot();
    let d = sim.ground_truth().door("door").unwrap();
    let model = jamb::learning::ArticulationModel::Revolute {
        center: d.axis_point.coords,
        axis: d.axis_direction.normalize(),
        radius: d.radius(),
        reference: Vector3::x(),
    };
    let mut mover = HandMover::new();
    let mut planner = hsr_stepping_planner();
    block_on(async {
        grasp_handle(&sim, &robot, &mut mover).await;
        let tare = Tare::take(&robot).await.unwrap();
        let params = OpeningStepParams::default();
        let step = opening_step(&robot, &mut planner, Some(&model), &tare, &params).await;
        assert!(step.is_ok_and(|r| !r.mismatch));
        assert_safe(&sim, "a step");
        let opened = sim.ground_truth().door("door").unwrap().position;
        let finished = for_at_most(
            &robot,
            0.3,
            opening_step(&robot, &mut planner, Some(&model), &tare, &params),
        )
        .await;
        assert!(!finished, "a step outlasts 0.3 s");
        assert_safe(&sim, "a halted step");
        // The next step goes on from where the halted one left the door.
        let step = opening_step(&robot, &mut planner, Some(&model), &tare, &params).await;
        assert!(step.is_ok_and(|r| !r.mismatch));
        assert!(sim.ground_truth().door("door").unwrap().position > opened + 0.1);
        assert_safe(&sim, "the step after");
    });
}

#[test]
fn a_panic_while_compliant_leaves_the_hand_stiff() {
    let sim = sim(&lever_door_world(None, 3));
    let robot = sim.robot();
    let soft = Compliance {
        linear: Vector3::repeat(100.0),
        angular: Vector3::repeat(10.0),
    };
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        block_on(async {
            let _hand = MotionGuard::compliant(&robot, soft).await.unwrap();
            assert!(sim.ground_truth().compliance().is_some());
            panic!("a skill's bug");
        })
    }));
    assert!(caught.is_err());
    assert_safe(&sim, "after a panic");
}

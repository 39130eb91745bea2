//! Opening steps in the simulator: the true model opens a hinged door to 80° and a drawer in
//! 5 cm steps below the slip limit; a pull along a fixed line on a hinged door builds
//! constraint force as the door turns away from it.
//! Ground truth supplies the "true model" hypothesis and scores the result.

use crate::sim_support::{
    backed_off, grasp_pose, hsr_stepping_planner, lever_door_world, sim, HandMover,
};
use futures::executor::block_on;
use jamb::backends::sim::SimBackend;
use jamb::learning::ArticulationModel;
use jamb::manipulation::{opening_step, OpeningStepParams, StepRecord, Tare};
use nalgebra::Vector3;

/// The grip holds 0.8 × 30 N.
const SLIP_LIMIT: f64 = 24.0;

/// Grasps `door`, then runs `steps` opening steps with `hypothesis` (from ground truth when
/// given); returns every step's record.
fn open(
    sim: &SimBackend,
    door: &str,
    hypothesis: Option<ArticulationModel>,
    steps: usize,
) -> Vec<StepRecord> {
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let mut mover = HandMover::new();
    let mut planner = hsr_stepping_planner();
    block_on(async {
        let d = truth.door(door).unwrap();
        let target = grasp_pose(&d, 0.05);
        mover
            .move_hand(&robot, &backed_off(&target, 0.12), 3.0)
            .await
            .unwrap();
        mover.move_hand(&robot, &target, 2.0).await.unwrap();
        assert!(robot.gripper.grasp(30.0).await.unwrap());
        let tare = Tare::take(&robot).await.unwrap();
        let mut records = Vec::new();
        for _ in 0..steps {
            let r = opening_step(
                &robot,
                &mut planner,
                hypothesis.as_ref(),
                &tare,
                &OpeningStepParams::default(),
            )
            .await
            .expect("step runs");
            let mismatch = r.mismatch;
            records.push(r);
            if mismatch {
                break;
            }
        }
        records
    })
}

fn max_force(records: &[StepRecord]) -> f64 {
    records
        .iter()
        .map(|r| r.max_constraint_force)
        .fold(0.0, f64::max)
}

#[test]
fn the_true_revolute_model_opens_the_door_to_80_degrees() {
    let sim = sim(&lever_door_world(None, 5));
    let d = sim.ground_truth().door("door").unwrap();
    let model = ArticulationModel::Revolute {
        center: d.axis_point.coords,
        axis: d.axis_direction.normalize(),
        radius: d.radius(),
        reference: Vector3::x(),
    };
    let records = open(&sim, "door", Some(model), 8);
    let door = sim.ground_truth().door("door").unwrap();
    eprintln!(
        "revolute: door at {:.1}°, max constraint force {:.2} N over {} steps",
        door.position.to_degrees(),
        max_force(&records),
        records.len()
    );
    assert!(records.iter().all(|r| !r.mismatch));
    assert!(
        (door.position.to_degrees() - 80.0).abs() < 3.0,
        "{:.1}°",
        door.position.to_degrees()
    );
    assert!(max_force(&records) < SLIP_LIMIT);
    assert!(sim.ground_truth().slips().is_empty());
    assert_eq!(records.iter().map(|r| r.executed).sum::<usize>(), 40);
}

#[test]
fn the_true_prismatic_model_opens_the_drawer_in_5_cm_steps() {
    let world = format!(
        "{}gripper: {{ slip_rate_per_metre: 0.0 }}\n",
        include_str!("../../config/worlds/drawer.yaml")
    );
    let sim = sim(&world);
    let d = sim.ground_truth().door("drawer").unwrap();
    let model = ArticulationModel::Prismatic {
        origin: d.grip_centre.coords,
        direction: d.axis_direction.normalize(),
    };
    let records = open(&sim, "drawer", Some(model), 6);
    let drawer = sim.ground_truth().door("drawer").unwrap();
    // Between steps the hand holds stiff where it is, which gives back the few millimetres
    // of drive the compliant hand lagged behind against friction; the next step rebuilds it.
    let measured: f64 = records
        .iter()
        .map(|r| {
            (r.handle_positions[r.handle_positions.len() - 1] - r.handle_positions[0])
                .dot(&d.axis_direction.normalize())
        })
        .sum();
    eprintln!(
        "prismatic: drawer at {:.3} m (steps measured {:.3} m), max constraint force {:.2} N",
        drawer.position,
        measured,
        max_force(&records)
    );
    assert!(records.iter().all(|r| !r.mismatch));
    assert!(
        drawer.position > 0.25 && drawer.position < 0.31,
        "{:.3} m",
        drawer.position
    );
    assert!(max_force(&records) < SLIP_LIMIT);
    assert!(sim.ground_truth().slips().is_empty());
}

#[test]
fn a_pull_along_a_fixed_line_on_a_hinged_door_builds_constraint_force_without_slipping() {
    let sim = sim(&lever_door_world(None, 5));
    // A wrong hypothesis: the drawer-like pull straight out of the shut door.
    let d = sim.ground_truth().door("door").unwrap();
    let wrong = ArticulationModel::Prismatic {
        origin: d.grip_centre.coords,
        direction: d.front_plane.normal.into_inner(),
    };
    let records = open(&sim, "door", Some(wrong), 12);
    let last = records.last().unwrap();
    let door = sim.ground_truth().door("door").unwrap();
    eprintln!(
        "fixed line: {} steps, constraint force {:.2} N first, {:.2} N last, door at {:.1}°",
        records.len(),
        records[0].max_constraint_force,
        last.max_constraint_force,
        door.position.to_degrees()
    );
    // Each step starts from where the handle is across the motion (the hand holds there,
    // stiff, between steps), so only the deviation within one step counts, and it grows as
    // the door turns away from the line: the evidence a mismatch and the learner read.
    assert!(
        last.max_constraint_force > 2.0 * records[0].max_constraint_force,
        "the force does not grow with the door's angle"
    );
    assert!(last.max_constraint_force < SLIP_LIMIT);
    assert!(sim.ground_truth().slips().is_empty(), "the grasp slipped");
    // The recorded handle trajectory starts at the grasp and has one point per waypoint.
    assert_eq!(last.hand_positions.len(), last.executed + 1);
}

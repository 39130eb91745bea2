//! Manipulation timings on the HSR: projection onto a TSR per stepping waypoint (1 cm along a
//! drawer, 1° about a hinge, from the previous waypoint's configuration), projection from
//! perturbed starts, and TSR distance evaluation (medians and p99 in microseconds, iteration
//! counts as counts); a collision check of the HSR against obstacle boxes; and CBiRRT planning
//! time on a reach-around problem (the hand under a shelf board, where the straight motion
//! from the folded arm sweeps through the board), without and with a path constraint: success
//! rate, median and p90 over seeds.

use std::time::Instant;

use jamb::learning::ArticulationModel;
use jamb::manipulation::{
    regions_from_model, waypoint_regions, Cbirrt, CbirrtParams, ChainCollisionChecker,
    CollisionCheckParams, CollisionWorld, ProjectionOptions, Projector, Tsr,
};
use jamb::robot::ik::PoseTarget;
use jamb::robot::interface::frames;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

/// The `p`-th percentile (nearest rank) of sorted samples.
fn percentile(sorted: &[f64], p: usize) -> f64 {
    sorted[(sorted.len() * p / 100).min(sorted.len() - 1)]
}

/// Prints the median and p99 of `samples`, in `unit`.
fn stats(name: &str, unit: &str, mut samples: Vec<f64>) {
    samples.sort_by(f64::total_cmp);
    let median = percentile(&samples, 50);
    let p99 = percentile(&samples, 99);
    println!(
        "{name}: median {median:.1} {unit}, p99 {p99:.1} {unit} over {} runs",
        samples.len()
    );
}

fn main() {
    let model = RobotModel::from_urdf_file(HSR).expect("HSR URDF");
    let mut ik = hsr::whole_body_ik(&model).expect("solver");
    let grasp = Isometry3::from_parts(
        Translation3::new(0.65, 0.05, 0.9),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
            Matrix3::from_columns(&[Vector3::z(), -Vector3::y(), Vector3::x()]),
        )),
    );
    let q0 = ik
        .solve(&PoseTarget { target: grasp }, None)
        .expect("reach")
        .q;
    let chain = ik.chain().clone();
    let mut weights = vec![1.0; chain.dof()];
    for n in hsr::BASE_JOINTS {
        weights[chain.variable_index(n).unwrap()] = hsr::BASE_WEIGHT;
    }
    let mut projector = Projector::new(
        chain.clone(),
        ProjectionOptions {
            joint_weights: weights,
            ..ProjectionOptions::default()
        },
    )
    .unwrap();
    let hand = chain.forward(&q0).unwrap();
    let pull = -Vector3::x();
    let drawer = ArticulationModel::Prismatic {
        origin: hand.translation.vector,
        direction: pull,
    };
    let door = ArticulationModel::Revolute {
        center: hand.translation.vector + Vector3::new(0.0, -0.7, 0.0),
        axis: Vector3::z(),
        radius: 0.7,
        reference: Vector3::y(),
    };
    for (name, model, amount, n) in [
        ("drawer 1 cm", drawer, 0.3, 30),
        ("door 1°", door, 30f64.to_radians(), 30),
    ] {
        let regions = regions_from_model(&model, &hand, &pull, amount).unwrap();
        let goal: Vec<f64> = regions.goal.bounds().iter().map(|b| b[0]).collect();
        let waypoints: Vec<Tsr> = waypoint_regions(
            &regions.constraint,
            &Vector6::zeros(),
            &Vector6::from_column_slice(&goal),
            n,
        )
        .unwrap();
        let mut samples = Vec::new();
        let mut iterations = Vec::new();
        for _ in 0..100 {
            let mut q = q0.clone();
            for w in &waypoints {
                let t = Instant::now();
                let p = projector.project(w, &mut q).unwrap();
                samples.push(t.elapsed().as_secs_f64() * 1e6);
                iterations.push(p.iterations as f64);
                assert!(p.converged);
            }
        }
        stats(
            &format!("projection per stepping waypoint, {name}"),
            "µs",
            samples,
        );
        stats(
            &format!("projection iterations per stepping waypoint, {name}"),
            "iterations",
            iterations,
        );
    }
    // Perturbed starts onto the drawer goal.
    let regions = regions_from_model(&drawer, &hand, &pull, 0.2).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut samples = Vec::new();
    for _ in 0..2000 {
        let mut q = q0.clone();
        for (j, v) in q.iter_mut().enumerate().skip(3) {
            *v = (*v + rng.random_range(-0.15..0.15)).clamp(chain.lower[j], chain.upper[j]);
        }
        let t = Instant::now();
        let p = projector.project(&regions.goal, &mut q).unwrap();
        samples.push(t.elapsed().as_secs_f64() * 1e6);
        assert!(p.converged);
    }
    stats(
        "projection from a perturbed start onto the drawer goal",
        "µs",
        samples,
    );
    let mut samples = Vec::new();
    let mut acc = 0.0;
    for _ in 0..20000 {
        let pose = regions.constraint.sample(&mut rng);
        let t = Instant::now();
        acc += regions.goal.distance(&pose);
        samples.push(t.elapsed().as_secs_f64() * 1e6);
    }
    stats(&format!("TSR distance (checksum {acc:.3})"), "µs", samples);
    reach_around(&model);
}

/// The palm's approach axis (z) pointing +x, ahead of the robot.
fn palm_forward() -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[Vector3::z(), -Vector3::y(), Vector3::x()],
    )))
}

/// CBiRRT from the folded arm to the hand under a shelf board, base held, 20 seeds; then
/// the same under a path constraint.
fn reach_around(model: &RobotModel) {
    let chain = KinematicChain::new(model, frames::ODOM, frames::HAND_PALM).unwrap();
    let q_rest = hsr::folded_configuration(model).unwrap();
    let mut q_start = vec![0.0; chain.dof()];
    chain.extract(&q_rest, &mut q_start).unwrap();
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "shelf_board",
            Isometry3::translation(0.75, 0.0, 0.65),
            Vector3::new(0.6, 1.0, 0.03),
        )
        .unwrap();
    let mut checker = ChainCollisionChecker::new(
        model,
        hsr::collision_model(model).unwrap(),
        chain.clone(),
        &q_rest,
        world,
        CollisionCheckParams::default(),
    )
    .unwrap();
    let goal = Tsr::new(
        Isometry3::from_parts(Translation3::new(0.6, 0.08, 0.45), palm_forward()),
        Isometry3::identity(),
        [
            [-0.01, 0.01],
            [-0.01, 0.01],
            [-0.01, 0.01],
            [0.0, 0.0],
            [0.0, 0.0],
            [-std::f64::consts::PI, std::f64::consts::PI],
        ],
    )
    .unwrap();
    let mut bounds: Vec<[f64; 2]> = (0..chain.dof())
        .map(|j| [chain.lower[j], chain.upper[j]])
        .collect();
    for name in hsr::BASE_JOINTS {
        let j = chain.variable_index(name).unwrap();
        bounds[j] = [q_start[j], q_start[j]];
    }

    // One collision check at random arm configurations.
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut samples = Vec::new();
    let mut free = 0usize;
    for _ in 0..5000 {
        let mut q = q_start.clone();
        for (j, v) in q.iter_mut().enumerate().skip(3) {
            *v = rng.random_range(chain.lower[j]..=chain.upper[j]);
        }
        let t = Instant::now();
        free += usize::from(checker.is_free(&q));
        samples.push(t.elapsed().as_secs_f64() * 1e6);
    }
    stats(
        &format!("HSR collision check against the shelf ({free} of 5000 free)"),
        "µs",
        samples,
    );

    cbirrt_seeds(
        "CBiRRT reach under a shelf (HSR arm, base held)",
        &chain,
        &q_start,
        &bounds,
        &goal,
        None,
        &mut checker,
    );

    // Under a path constraint (palm facing ahead, as with a tray) from under a higher board
    // to above it: the hand has to back out first.
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "high_board",
            Isometry3::translation(0.75, 0.0, 0.9),
            Vector3::new(0.6, 1.0, 0.03),
        )
        .unwrap();
    checker.set_world(world);
    let upright = Tsr::new(
        Isometry3::from_parts(Translation3::new(0.5, 0.08, 0.7), palm_forward()),
        Isometry3::identity(),
        [
            [-0.5, 0.5],
            [-0.5, 0.5],
            [-0.5, 0.5],
            [0.0, 0.0],
            [0.0, 0.0],
            [-std::f64::consts::PI, std::f64::consts::PI],
        ],
    )
    .unwrap();
    let mut weights = vec![1.0; chain.dof()];
    for name in hsr::BASE_JOINTS {
        weights[chain.variable_index(name).unwrap()] = 0.0;
    }
    let mut projector = Projector::new(
        chain.clone(),
        ProjectionOptions {
            joint_weights: weights,
            ..ProjectionOptions::default()
        },
    )
    .unwrap();
    let under = goal.with_frame(Isometry3::from_parts(
        Translation3::new(0.6, 0.08, 0.7),
        palm_forward(),
    ));
    let mut q_under = q_start.clone();
    assert!(projector.project(&under, &mut q_under).unwrap().converged);
    let above = goal.with_frame(Isometry3::from_parts(
        Translation3::new(0.5, 0.08, 1.1),
        palm_forward(),
    ));
    cbirrt_seeds(
        "CBiRRT under a path constraint, from under a board to above it",
        &chain,
        &q_under,
        &bounds,
        &above,
        Some(&upright),
        &mut checker,
    );
}

/// Plans with seeds `0..20` and prints the success rate, median and p90 of the runs that
/// succeeded.
fn cbirrt_seeds(
    name: &str,
    chain: &KinematicChain,
    q_start: &[f64],
    bounds: &[[f64; 2]],
    goal: &Tsr,
    constraint: Option<&Tsr>,
    checker: &mut ChainCollisionChecker,
) {
    const SEEDS: u64 = 20;
    let max_iterations = 5000;
    let mut planning = Vec::new();
    let mut total = Vec::new();
    let mut iterations = Vec::new();
    let mut nodes = Vec::new();
    let mut checks = Vec::new();
    let mut lengths = Vec::new();
    for seed in 0..SEEDS {
        let projector = Projector::new(chain.clone(), ProjectionOptions::default()).unwrap();
        let mut planner = Cbirrt::new(
            projector,
            CbirrtParams {
                seed,
                max_iterations,
                sampling_bounds: bounds.to_vec(),
                ..CbirrtParams::default()
            },
        )
        .unwrap();
        if let Ok(plan) = planner.plan(q_start, goal, constraint, &mut checker.validity()) {
            let s = plan.stats;
            planning.push(s.planning_time.as_secs_f64() * 1e3);
            total.push((s.planning_time + s.smoothing_time).as_secs_f64() * 1e3);
            iterations.push(s.iterations as f64);
            nodes.push((s.start_tree_nodes + s.goal_tree_nodes) as f64);
            checks.push(s.validity_checks as f64);
            lengths.push((s.raw_length, s.smoothed_length));
        }
    }
    println!(
        "{name} ({max_iterations} iterations budget): {} of {SEEDS} seeds succeeded",
        planning.len()
    );
    if planning.is_empty() {
        return;
    }
    for (name, unit, mut v) in [
        ("  planning time", "ms", planning),
        ("  planning + smoothing time", "ms", total),
        ("  iterations", "iterations", iterations),
        ("  tree nodes", "nodes", nodes),
        ("  validity checks", "checks", checks),
    ] {
        v.sort_by(f64::total_cmp);
        println!(
            "{name}: median {:.1} {unit}, p90 {:.1} {unit}",
            percentile(&v, 50),
            percentile(&v, 90)
        );
    }
    let mut raw: Vec<f64> = lengths.iter().map(|l| l.0).collect();
    let mut smooth: Vec<f64> = lengths.iter().map(|l| l.1).collect();
    raw.sort_by(f64::total_cmp);
    smooth.sort_by(f64::total_cmp);
    println!(
        "  joint-space path length: median {:.2} raw, {:.2} after shortcutting",
        percentile(&raw, 50),
        percentile(&smooth, 50)
    );
}

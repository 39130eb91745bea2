//! Manipulation timings on the HSR: projection onto a TSR per stepping waypoint (1 cm along a
//! drawer, 1° about a hinge, from the previous waypoint's configuration), projection from
//! perturbed starts, and TSR distance evaluation. Prints medians and p99 in microseconds.

use std::time::Instant;

use jamb::learning::ArticulationModel;
use jamb::manipulation::{regions_from_model, waypoint_regions, ProjectionOptions, Projector, Tsr};
use jamb::robot::ik::PoseTarget;
use jamb::robot::{hsr, RobotModel};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

fn stats(name: &str, mut samples: Vec<f64>) {
    samples.sort_by(f64::total_cmp);
    let median = samples[samples.len() / 2];
    let p99 = samples[(samples.len() * 99 / 100).min(samples.len() - 1)];
    println!(
        "{name}: median {median:.1} µs, p99 {p99:.1} µs over {} runs",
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
            samples,
        );
        stats(&format!("  (iterations, not µs) {name}"), iterations);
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
    stats(&format!("TSR distance (checksum {acc:.3})"), samples);
}

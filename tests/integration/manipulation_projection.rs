//! Projection onto the drawer and hinged-door regions converges on the HSR from perturbed
//! starts (the 5-joint arm needs the omni base for a 6-D pose, weighted down).

use jamb::learning::ArticulationModel;
use jamb::manipulation::{drawer_regions, regions_from_model, ProjectionOptions, Projector, Tsr};
use jamb::robot::ik::PoseTarget;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

/// The palm facing +x (into a door ahead), palm x up, at a handle height.
fn handle_grasp() -> Isometry3<f64> {
    let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        Vector3::z(),
        -Vector3::y(),
        Vector3::x(),
    ]));
    Isometry3::from_parts(
        Translation3::new(0.65, 0.05, 0.9),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

fn setup() -> (KinematicChain, Vec<f64>) {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let mut ik = hsr::whole_body_ik(&model).unwrap();
    let q = ik
        .solve(
            &PoseTarget {
                target: handle_grasp(),
            },
            None,
        )
        .unwrap()
        .q;
    (ik.chain().clone(), q)
}

/// Projects `trials` perturbations of `q0` onto `tsr`; returns the worst final distance,
/// the largest iteration count and the largest base motion (m).
fn project_perturbed(
    chain: &KinematicChain,
    q0: &[f64],
    tsr: &Tsr,
    trials: usize,
) -> (f64, usize, f64) {
    let mut weights = vec![1.0; chain.dof()];
    for name in hsr::BASE_JOINTS {
        weights[chain.variable_index(name).unwrap()] = hsr::BASE_WEIGHT;
    }
    let mut projector = Projector::new(
        chain.clone(),
        ProjectionOptions {
            joint_weights: weights,
            ..ProjectionOptions::default()
        },
    )
    .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut worst, mut iters, mut base) = (0.0f64, 0usize, 0.0f64);
    for _ in 0..trials {
        let mut q: Vec<f64> = q0.to_vec();
        for (j, v) in q.iter_mut().enumerate().skip(3) {
            *v = (*v + rng.random_range(-0.15..0.15)).clamp(chain.lower[j], chain.upper[j]);
        }
        let p = projector.project(tsr, &mut q).unwrap();
        assert!(
            p.converged,
            "distance {} after {} iterations",
            p.distance, p.iterations
        );
        let pose = chain.forward(&q).unwrap();
        assert!(tsr.distance(&pose) < 1e-5);
        worst = worst.max(p.distance);
        iters = iters.max(p.iterations);
        base = base.max((q[0] - q0[0]).hypot(q[1] - q0[1]));
    }
    (worst, iters, base)
}

#[test]
fn projection_converges_onto_the_drawer_constraint_and_goal() {
    let (chain, q0) = setup();
    let hand = chain.forward(&q0).unwrap();
    let regions = drawer_regions(hand, Isometry3::identity(), 0.2).unwrap();
    for tsr in [regions.constraint, regions.goal] {
        let (worst, iters, base) = project_perturbed(&chain, &q0, &tsr, 10);
        eprintln!("drawer: worst {worst:.2e}, {iters} iterations, base moved {base:.3} m");
        assert!(
            base < 0.25,
            "the base moves at most about the pull: {base:.3} m"
        );
    }
}

#[test]
fn projection_converges_onto_the_door_regions_from_a_learned_hinge() {
    let (chain, q0) = setup();
    let hand = chain.forward(&q0).unwrap();
    let hinge = hand.translation.vector + Vector3::new(0.0, -0.7, 0.0);
    let model = ArticulationModel::Revolute {
        center: hinge,
        axis: Vector3::z(),
        radius: 0.7,
        reference: Vector3::y(),
    };
    let regions = regions_from_model(&model, &hand, &-Vector3::x(), 0.25).unwrap();
    for tsr in [regions.constraint, regions.goal] {
        let (worst, iters, base) = project_perturbed(&chain, &q0, &tsr, 10);
        eprintln!("door: worst {worst:.2e}, {iters} iterations, base moved {base:.3} m");
    }
}

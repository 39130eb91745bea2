//! IK: reaches random reachable targets within limits, keeps the HSR base still when the arm
//! alone reaches, moves it when not, supports position-only and free-axis tasks, and fails
//! with `IkUnreachable` and the remaining error otherwise.

use jamb::robot::ik::{FreeAxisTarget, IkError, IkOptions, IkSolver, PoseTarget, PositionTarget};
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");

fn hsr_solver() -> (RobotModel, IkSolver) {
    let model = RobotModel::from_urdf_file(HSR).unwrap();
    let solver = hsr::whole_body_ik(&model).unwrap();
    (model, solver)
}

fn random_targets(
    model: &RobotModel,
    chain: &KinematicChain,
    n: usize,
    seed: u64,
) -> Vec<Isometry3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut qc = vec![0.0; chain.dof()];
    (0..n)
        .map(|_| {
            let q = model.random_configuration(&mut rng);
            chain.extract(&q, &mut qc).unwrap();
            chain.forward(&qc).unwrap()
        })
        .collect()
}

#[test]
fn arm7_reaches_random_targets_within_limits() {
    let model = RobotModel::from_urdf_file(ARM7).unwrap();
    let chain = KinematicChain::new(&model, "arm7_link0", "arm7_hand_tcp").unwrap();
    let mut solver = IkSolver::new(chain.clone(), IkOptions::default()).unwrap();
    let targets = random_targets(&model, &chain, 60, 5);
    let mut solved = 0;
    for target in &targets {
        if let Ok(sol) = solver.solve(&PoseTarget { target: *target }, None) {
            let pose = chain.forward(&sol.q).unwrap();
            assert!((pose.translation.vector - target.translation.vector).norm() < 1e-4);
            assert!(pose.rotation.angle_to(&target.rotation) < 1e-3);
            assert!(
                chain.within_limits(&sol.q, 0.0),
                "limits violated: {:?}",
                sol.q
            );
            solved += 1;
        }
    }
    assert!(solved >= 58, "solved only {solved} of {}", targets.len());
}

#[test]
fn hsr_base_stays_when_the_arm_reaches() {
    let (_, mut solver) = hsr_solver();
    let chain = solver.chain().clone();
    // A pose the arm reaches from the origin: lift 0.3, arm flexed forward, wrist level.
    let mut q = vec![0.0; chain.dof()];
    q[chain.variable_index("arm_lift_joint").unwrap()] = 0.3;
    q[chain.variable_index("arm_flex_joint").unwrap()] = -1.2;
    q[chain.variable_index("wrist_flex_joint").unwrap()] = -0.4;
    let target = chain.forward(&q).unwrap();
    let seed = vec![0.0; chain.dof()];
    let sol = solver.solve(&PoseTarget { target }, Some(&seed)).unwrap();
    for name in hsr::BASE_JOINTS {
        assert_eq!(
            sol.q[chain.variable_index(name).unwrap()],
            0.0,
            "{name} moved"
        );
    }
    assert!(sol.position_error < 1e-5 && sol.rotation_error < 1e-4);
}

#[test]
fn hsr_base_moves_when_the_arm_cannot_reach() {
    let (_, mut solver) = hsr_solver();
    let chain = solver.chain().clone();
    let target = Isometry3::from_parts(
        Translation3::new(2.5, -1.0, 0.8),
        UnitQuaternion::from_euler_angles(0.0, std::f64::consts::FRAC_PI_2, 0.3),
    );
    let sol = solver.solve(&PoseTarget { target }, None).unwrap();
    let x = sol.q[chain.variable_index("odom_x").unwrap()];
    assert!(x > 1.0, "base did not move: {:?}", sol.q);
    let pose = chain.forward(&sol.q).unwrap();
    assert!((pose.translation.vector - target.translation.vector).norm() < 1e-4);
}

#[test]
fn unreachable_target_reports_remaining_error() {
    let (_, mut solver) = hsr_solver();
    let target = Isometry3::translation(0.0, 0.0, 3.0); // far above the highest lift
    match solver.solve(&PoseTarget { target }, None) {
        Err(IkError::Unreachable {
            position_error,
            best_q,
            ..
        }) => {
            assert!(position_error > 0.5, "remaining error {position_error}");
            assert!(solver.chain().within_limits(&best_q, 0.0));
        }
        other => panic!("expected IkUnreachable, got {other:?}"),
    }
}

#[test]
fn position_only_and_free_axis_tasks() {
    let model = RobotModel::from_urdf_file(ARM7).unwrap();
    let chain = KinematicChain::new(&model, "arm7_link0", "arm7_hand_tcp").unwrap();
    let mut solver = IkSolver::new(chain.clone(), IkOptions::default()).unwrap();
    let p = Vector3::new(0.4, 0.2, 0.5);
    let sol = solver.solve(&PositionTarget { target: p }, None).unwrap();
    assert!((chain.forward(&sol.q).unwrap().translation.vector - p).norm() < 1e-4);

    // Free rotation about the tool's z axis: only the z axis direction must match.
    let target = Isometry3::from_parts(
        Translation3::new(0.5, -0.1, 0.3),
        UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.7),
    );
    let task = FreeAxisTarget {
        target,
        axis: Vector3::z_axis(),
    };
    let sol = solver.solve(&task, None).unwrap();
    let pose = chain.forward(&sol.q).unwrap();
    let z = pose.rotation * Vector3::z();
    let z_star = target.rotation * Vector3::z();
    assert!(
        (z - z_star).norm() < 1e-3
            && (pose.translation.vector - target.translation.vector).norm() < 1e-4
    );
}

#[test]
fn solves_are_deterministic_and_inputs_checked() {
    let (model, mut solver) = hsr_solver();
    let chain = solver.chain().clone();
    let targets = random_targets(&model, &chain, 5, 9);
    let a: Vec<_> = targets
        .iter()
        .map(|t| solver.solve(&PoseTarget { target: *t }, None).map(|s| s.q))
        .collect();
    let b: Vec<_> = targets
        .iter()
        .rev()
        .map(|t| solver.solve(&PoseTarget { target: *t }, None).map(|s| s.q))
        .collect();
    let b: Vec<_> = b.into_iter().rev().collect();
    assert_eq!(a, b);
    assert!(matches!(
        solver.solve(&PoseTarget { target: targets[0] }, Some(&[0.0; 3])),
        Err(IkError::BadSeed(_))
    ));
    let nan_seed = vec![f64::NAN; chain.dof()];
    assert!(matches!(
        solver.solve(&PoseTarget { target: targets[0] }, Some(&nan_seed)),
        Err(IkError::BadSeed(_))
    ));
    let bad = IkOptions {
        joint_weights: vec![1.0; 2],
        ..IkOptions::default()
    };
    assert!(matches!(
        IkSolver::new(chain.clone(), bad),
        Err(IkError::BadOptions(_))
    ));
    let nan_target = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        solver.solve(&PoseTarget { target: nan_target }, None),
        Err(IkError::NonFiniteObjective)
    ));
}

#[test]
fn collision_filter_rejects_solutions_in_collision() {
    use jamb::robot::collision::WorldObject;
    let (model, mut solver) = hsr_solver();
    let chain = solver.chain().clone();
    let mut collision = hsr::collision_model(&model).unwrap();
    // A table top at 0.70 m in front; reach just above it with the palm facing down.
    let table = [WorldObject::cuboid(
        "table",
        Isometry3::translation(0.9, 0.0, 0.675),
        Vector3::new(0.6, 1.0, 0.05),
    )
    .unwrap()];
    let target = Isometry3::from_parts(
        Translation3::new(0.75, 0.05, 0.82),
        UnitQuaternion::from_euler_angles(0.0, std::f64::consts::PI, 0.0),
    );
    let mut q_full = model.neutral_configuration();
    let mut calls = 0;
    let sol = solver
        .solve_filtered(&PoseTarget { target }, None, |q| {
            calls += 1;
            chain.insert(q, &mut q_full).unwrap();
            collision.is_free(&model, &q_full, &table, 0.005).unwrap()
        })
        .unwrap();
    assert!(calls >= 1);
    chain.insert(&sol.q, &mut q_full).unwrap();
    assert!(collision.is_free(&model, &q_full, &table, 0.005).unwrap());
    let refused = solver.solve_filtered(&PoseTarget { target }, None, |_| false);
    assert!(
        matches!(refused, Err(IkError::AllRejected { .. })),
        "{refused:?}"
    );
}

/// A user-defined task: keep the tool origin on the plane z = height (any x, y, orientation),
/// the way Task Space Region bounds will plug in.
struct OnPlane {
    height: f64,
}

impl jamb::robot::ik::IkObjective for OnPlane {
    fn residual(&self, tip: &Isometry3<f64>) -> jamb::robot::ik::Residual {
        let mut projector = nalgebra::Matrix6::zeros();
        projector[(2, 2)] = 1.0;
        jamb::robot::ik::Residual {
            error: nalgebra::Vector6::new(0.0, 0.0, self.height - tip.translation.z, 0.0, 0.0, 0.0),
            projector: Some(projector),
        }
    }
}

#[test]
fn custom_objectives_plug_in() {
    let model = RobotModel::from_urdf_file(ARM7).unwrap();
    let chain = KinematicChain::new(&model, "arm7_link0", "arm7_hand_tcp").unwrap();
    let mut solver = IkSolver::new(chain.clone(), IkOptions::default()).unwrap();
    let seed = [0.3, -0.2, 0.1, -1.5, 0.2, 1.4, 0.5];
    let sol = solver
        .solve(&OnPlane { height: 0.25 }, Some(&seed))
        .unwrap();
    assert!((chain.forward(&sol.q).unwrap().translation.z - 0.25).abs() < 1e-5);
    // Directions the task leaves free barely move: the solution stays near the seed.
    let moved: f64 = sol.q.iter().zip(&seed).map(|(a, b)| (a - b).abs()).sum();
    assert!(moved < 2.0, "moved {moved}");
}

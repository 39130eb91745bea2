//! The geometric Jacobian agrees with central finite differences of chain FK.

use jamb::robot::jacobian::chain_jacobian;
use jamb::robot::{KinematicChain, RobotModel};
use nalgebra::Matrix6xX;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const OURS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");

fn check(path: &str, base: &str, tip: &str) {
    let model = RobotModel::from_urdf_file(path).unwrap();
    let chain = KinematicChain::new(&model, base, tip).unwrap();
    let n = chain.dof();
    let mut j = Matrix6xX::zeros(n);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let h = 1e-6;
    let mut qc = vec![0.0; n];
    for _ in 0..100 {
        let q = model.random_configuration(&mut rng);
        chain.extract(&q, &mut qc).unwrap();
        let pose = chain_jacobian(&chain, &qc, &mut j).unwrap();
        assert!(
            (pose.to_homogeneous() - chain.forward(&qc).unwrap().to_homogeneous())
                .abs()
                .max()
                < 1e-12
        );
        for i in 0..n {
            let mut qp = qc.clone();
            let mut qm = qc.clone();
            qp[i] += h;
            qm[i] -= h;
            let (tp, tm) = (chain.forward(&qp).unwrap(), chain.forward(&qm).unwrap());
            let v = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
            // ω ≈ log(R₊ R₋ᵀ) / 2h (base frame).
            let w = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * h);
            let col = j.column(i);
            for k in 0..3 {
                assert!(
                    (col[k] - v[k]).abs() < 1e-6,
                    "{tip} col {i} lin {k}: {} vs {}",
                    col[k],
                    v[k]
                );
                assert!(
                    (col[k + 3] - w[k]).abs() < 1e-6,
                    "{tip} col {i} ang {k}: {} vs {}",
                    col[k + 3],
                    w[k]
                );
            }
        }
    }
}

#[test]
fn hsr_whole_body_jacobian_matches_finite_differences() {
    check(OURS, "odom", "hand_palm_link");
}

#[test]
fn hsr_head_chain_with_mimic_torso_matches_finite_differences() {
    // The head chain passes through torso_lift_joint, which mimics arm_lift_joint × 0.5.
    check(OURS, "odom", "head_rgbd_sensor_link");
}

#[test]
fn arm7_jacobian_matches_finite_differences() {
    check(ARM7, "arm7_link0", "arm7_hand_tcp");
}

#[test]
fn wrong_sizes_are_errors() {
    let model = RobotModel::from_urdf_file(ARM7).unwrap();
    let chain = KinematicChain::new(&model, "arm7_link0", "arm7_hand_tcp").unwrap();
    let mut j = Matrix6xX::zeros(3);
    assert!(chain_jacobian(&chain, &[0.0; 7], &mut j).is_err());
}

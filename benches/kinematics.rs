//! Kinematics benchmark: FK and Jacobian cost, and IK success rate and solve time on 1,000
//! random reachable targets (FK of random in-limit configurations, fixed seed) for the HSR
//! whole body (arm + virtual base) and for the 7-DoF arm in `urdf/arm7.urdf`.
//!
//! Run with `cargo bench --bench kinematics`. A solve succeeds when the returned
//! configuration is within limits and its FK (recomputed here) is within 1 mm and 0.01 rad of
//! the target. Every solve starts from the same seed: the configuration nearest zero.

use std::hint::black_box;
use std::time::Instant;

use jamb::robot::ik::{IkOptions, IkSolver, PoseTarget};
use jamb::robot::interface::frames;
use jamb::robot::jacobian::chain_jacobian;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::Matrix6xX;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");
const CASES: usize = 1000;

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() as f64 - 1.0) * p).round() as usize]
}

/// Times `f` over `reps` calls and prints the median per call over 15 batches.
fn time_per_call(name: &str, reps: usize, mut f: impl FnMut()) {
    let mut batches = Vec::new();
    for _ in 0..15 {
        let t = Instant::now();
        for _ in 0..reps {
            f();
        }
        batches.push(t.elapsed().as_secs_f64() * 1e9 / reps as f64);
    }
    batches.sort_by(f64::total_cmp);
    println!(
        "{name}: {:.0} ns per call (median of 15 batches)",
        batches[7]
    );
}

/// A random in-limit chain configuration; variables listed in `ranges` use that range instead.
fn sample(chain: &KinematicChain, ranges: &[(usize, f64, f64)], rng: &mut ChaCha8Rng) -> Vec<f64> {
    (0..chain.dof())
        .map(|i| {
            if let Some(&(_, lo, hi)) = ranges.iter().find(|r| r.0 == i) {
                if lo == hi {
                    lo
                } else {
                    rng.random_range(lo..=hi)
                }
            } else if chain.continuous[i] {
                rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
            } else {
                rng.random_range(chain.lower[i]..=chain.upper[i])
            }
        })
        .collect()
}

/// Solves 1,000 targets and prints success rate, median / p99 / max time, mean iterations and
/// how many solutions moved the variables in `watch` away from the seed.
fn run_ik(name: &str, solver: &mut IkSolver, ranges: &[(usize, f64, f64)], watch: &[usize]) {
    let chain = solver.chain().clone();
    let seed: Vec<f64> = (0..chain.dof())
        .map(|i| 0.0_f64.clamp(chain.lower[i], chain.upper[i]))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let (mut successes, mut moved) = (0, 0);
    let mut micros = Vec::with_capacity(CASES);
    let mut iterations = 0usize;
    let mut watched_motion = 0.0;
    for _ in 0..CASES {
        let target = chain.forward(&sample(&chain, ranges, &mut rng)).unwrap();
        let start = Instant::now();
        let result = solver.solve(&PoseTarget { target }, Some(&seed));
        micros.push(start.elapsed().as_secs_f64() * 1e6);
        match result {
            Ok(sol) => {
                iterations += sol.iterations;
                let pose = chain.forward(&sol.q).unwrap();
                let dp = (pose.translation.vector - target.translation.vector).norm();
                let dr = pose.rotation.angle_to(&target.rotation);
                if dp < 1e-3 && dr < 0.01 && chain.within_limits(&sol.q, 0.0) {
                    successes += 1;
                }
                if watch.iter().any(|&i| sol.q[i] != seed[i]) {
                    moved += 1;
                }
                let d = watch
                    .iter()
                    .map(|&i| (sol.q[i] - seed[i]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                watched_motion += d;
            }
            Err(jamb::robot::ik::IkError::Unreachable { iterations: it, .. }) => iterations += it,
            Err(e) => panic!("{e}"),
        }
    }
    micros.sort_by(f64::total_cmp);
    println!(
        "{name}: success {successes}/{CASES} ({:.1}%), median {:.1} µs, p99 {:.1} µs, max {:.1} µs, mean iterations {:.1}",
        100.0 * successes as f64 / CASES as f64,
        percentile(&micros, 0.5),
        percentile(&micros, 0.99),
        micros[CASES - 1],
        iterations as f64 / CASES as f64,
    );
    if !watch.is_empty() {
        println!(
            "  solutions that moved the base: {moved}/{CASES}, mean base motion {:.3} (‖Δx, Δy, Δθ‖)",
            watched_motion / CASES as f64
        );
    }
}

fn main() {
    let hsr_model = RobotModel::from_urdf_file(HSR).unwrap();
    let arm7_model = RobotModel::from_urdf_file(ARM7).unwrap();
    let hsr_chain = KinematicChain::new(&hsr_model, frames::ODOM, frames::HAND_PALM).unwrap();
    let arm7_chain = KinematicChain::new(&arm7_model, "arm7_link0", "arm7_hand_tcp").unwrap();

    // --- FK and Jacobian ---
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let q_full = hsr_model.random_configuration(&mut rng);
    let mut q_hsr = vec![0.0; hsr_chain.dof()];
    hsr_chain.extract(&q_full, &mut q_hsr).unwrap();
    let mut poses = vec![nalgebra::Isometry3::identity(); hsr_model.links.len()];
    time_per_call("HSR full-tree FK (all 51 links)", 20_000, || {
        jamb::robot::kinematics::forward_kinematics_into(
            &hsr_model,
            black_box(&q_full),
            &mut poses,
        )
        .unwrap();
    });
    time_per_call("HSR chain FK odom→hand_palm_link", 200_000, || {
        black_box(hsr_chain.forward(black_box(&q_hsr)).unwrap());
    });
    let mut jac = Matrix6xX::zeros(hsr_chain.dof());
    time_per_call("HSR chain FK + Jacobian (8 DoF)", 200_000, || {
        black_box(chain_jacobian(&hsr_chain, black_box(&q_hsr), &mut jac).unwrap());
    });
    let q7 = arm7_model.random_configuration(&mut rng);
    let mut jac7 = Matrix6xX::zeros(7);
    time_per_call("arm7 chain FK + Jacobian (7 DoF)", 200_000, || {
        black_box(chain_jacobian(&arm7_chain, black_box(&q7), &mut jac7).unwrap());
    });

    // --- IK ---
    let base: Vec<usize> = hsr::BASE_JOINTS
        .iter()
        .map(|n| hsr_chain.variable_index(n).unwrap())
        .collect();
    let mut whole_body = hsr::whole_body_ik(&hsr_model).unwrap();
    run_ik(
        "IK HSR whole body, base within 1 m (odom→hand_palm_link, 8 DoF)",
        &mut whole_body,
        &[(base[0], -1.0, 1.0), (base[1], -1.0, 1.0)],
        &base,
    );
    run_ik(
        "IK HSR whole body, base anywhere in its ±10 m limits",
        &mut whole_body,
        &[],
        &base,
    );
    run_ik(
        "IK HSR whole body, targets the arm reaches with the base at the seed",
        &mut whole_body,
        &[
            (base[0], 0.0, 0.0),
            (base[1], 0.0, 0.0),
            (base[2], 0.0, 0.0),
        ],
        &base,
    );
    let arm_chain =
        KinematicChain::new(&hsr_model, frames::BASE_FOOTPRINT, frames::HAND_PALM).unwrap();
    let mut arm_only = IkSolver::new(arm_chain, IkOptions::default()).unwrap();
    run_ik(
        "IK HSR arm only (base_footprint→hand_palm_link, 5 DoF)",
        &mut arm_only,
        &[],
        &[],
    );
    let mut arm7 = IkSolver::new(arm7_chain, IkOptions::default()).unwrap();
    run_ik(
        "IK arm7 (arm7_link0→arm7_hand_tcp, 7 DoF)",
        &mut arm7,
        &[],
        &[],
    );
}

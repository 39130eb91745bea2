//! Kinematics benchmark: FK and Jacobian cost, and IK success rate and solve time on 1,000
//! random reachable targets (FK of random in-limit configurations, fixed seed) for the HSR
//! whole body (arm + virtual base) and for the 7-DoF arm in `urdf/arm7.urdf`.
//!
//! Run with `cargo bench --bench kinematics`. Success means the returned configuration is
//! within limits and its FK is within 1 mm and 0.01 rad of the target.

use std::hint::black_box;
use std::time::Instant;

use jamb::robot::ik::{IkOptions, IkSolver, PoseTarget};
use jamb::robot::jacobian::chain_jacobian;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::Matrix6xX;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");
const ARM7: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/arm7.urdf");
const CASES: usize = 1000;

struct Stats {
    successes: usize,
    micros: Vec<f64>,
    iterations: Vec<usize>,
    base_moved_when_arm_could_reach: usize,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let idx = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[idx]
}

fn report(name: &str, mut s: Stats) {
    s.micros.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let mean_it = s.iterations.iter().sum::<usize>() as f64 / s.iterations.len() as f64;
    println!(
        "{name}: success {}/{} ({:.1}%), median {:.1} µs, p99 {:.1} µs, max {:.1} µs, mean iterations {:.1}",
        s.successes,
        CASES,
        100.0 * s.successes as f64 / CASES as f64,
        percentile(&s.micros, 0.5),
        percentile(&s.micros, 0.99),
        s.micros.last().unwrap(),
        mean_it,
    );
    if s.base_moved_when_arm_could_reach > 0 {
        println!(
            "  base moved although the arm alone reached: {}",
            s.base_moved_when_arm_could_reach
        );
    }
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
    batches.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "{name}: {:.0} ns per call (median of 15 batches)",
        batches[7]
    );
}

fn run_ik(
    name: &str,
    chain: &KinematicChain,
    options: IkOptions,
    sample: &mut dyn FnMut(&mut ChaCha8Rng) -> Vec<f64>,
    seed_q: &[f64],
    base_vars: &[usize],
) {
    let mut solver = IkSolver::new(chain.clone(), options).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let mut stats = Stats {
        successes: 0,
        micros: Vec::new(),
        iterations: Vec::new(),
        base_moved_when_arm_could_reach: 0,
    };
    for _ in 0..CASES {
        let q_true = sample(&mut rng);
        let target = chain.forward(&q_true);
        let objective = PoseTarget { target };
        let start = Instant::now();
        let result = solver.solve(&objective, Some(seed_q));
        stats.micros.push(start.elapsed().as_secs_f64() * 1e6);
        match result {
            Ok(sol) => {
                stats.iterations.push(sol.iterations);
                let pose = chain.forward(&sol.q);
                let dp = (pose.translation.vector - target.translation.vector).norm();
                let dr = pose.rotation.angle_to(&target.rotation);
                if dp < 1e-3 && dr < 0.01 && chain.within_limits(&sol.q, 1e-12) {
                    stats.successes += 1;
                }
                let base_moved = base_vars
                    .iter()
                    .any(|&i| (sol.q[i] - seed_q[i]).abs() > 1e-12);
                if base_moved && sol.attempts <= solver.options().primary_attempts {
                    stats.base_moved_when_arm_could_reach += 1;
                }
            }
            Err(e) => {
                stats.iterations.push(match e {
                    jamb::robot::ik::IkError::Unreachable { iterations, .. } => iterations,
                    _ => 0,
                });
            }
        }
    }
    report(name, stats);
}

fn main() {
    let hsr_model = RobotModel::from_urdf_file(HSR).unwrap();
    let arm7_model = RobotModel::from_urdf_file(ARM7).unwrap();
    let hsr_chain = KinematicChain::new(&hsr_model, hsr::ODOM_FRAME, hsr::HAND_PALM).unwrap();
    let arm7_chain = KinematicChain::new(&arm7_model, "arm7_link0", "arm7_hand_tcp").unwrap();

    // --- FK and Jacobian ---
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let q_full = hsr_model.random_configuration(&mut rng);
    let mut q_hsr = vec![0.0; hsr_chain.dof()];
    hsr_chain.extract(&q_full, &mut q_hsr);
    let mut poses = vec![nalgebra::Isometry3::identity(); hsr_model.links.len()];
    time_per_call("HSR full-tree FK (all links)", 20_000, || {
        jamb::robot::kinematics::forward_kinematics_into(
            &hsr_model,
            black_box(&q_full),
            &mut poses,
        )
        .unwrap();
    });
    time_per_call("HSR chain FK odom→hand_palm_link", 200_000, || {
        black_box(hsr_chain.forward(black_box(&q_hsr)));
    });
    let mut jac = Matrix6xX::zeros(hsr_chain.dof());
    time_per_call("HSR chain FK + Jacobian", 200_000, || {
        black_box(chain_jacobian(&hsr_chain, black_box(&q_hsr), &mut jac).unwrap());
    });
    let q7 = arm7_model.random_configuration(&mut rng);
    let mut jac7 = Matrix6xX::zeros(7);
    time_per_call("arm7 chain FK + Jacobian", 200_000, || {
        black_box(chain_jacobian(&arm7_chain, black_box(&q7), &mut jac7).unwrap());
    });

    // --- IK: HSR whole body ---
    let base_vars: Vec<usize> = hsr::BASE_JOINTS
        .iter()
        .map(|n| hsr_chain.variable_index(n).unwrap())
        .collect();
    let (lo, hi) = (hsr_chain.lower.clone(), hsr_chain.upper.clone());
    let continuous = hsr_chain.continuous.clone();
    let bv = base_vars.clone();
    let mut sample_hsr = move |rng: &mut ChaCha8Rng| -> Vec<f64> {
        (0..lo.len())
            .map(|i| {
                if bv[..2].contains(&i) {
                    // Base position within 1 m of the start (the odom limits are ±10 m).
                    rng.random_range(-1.0..=1.0)
                } else if continuous[i] {
                    rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
                } else {
                    rng.random_range(lo[i]..=hi[i])
                }
            })
            .collect()
    };
    let hsr_seed: Vec<f64> = (0..hsr_chain.dof())
        .map(|i| 0.0_f64.clamp(hsr_chain.lower[i], hsr_chain.upper[i]))
        .collect();
    let options = jamb::robot::ik::IkOptions::whole_body(&hsr_chain, &hsr::BASE_JOINTS, 0.25, 2);
    run_ik(
        "IK HSR whole body (odom→hand_palm_link, 8 DoF)",
        &hsr_chain,
        options,
        &mut sample_hsr,
        &hsr_seed,
        &base_vars,
    );

    // --- IK: HSR with the base near the target (arm alone can mostly reach) ---
    let arm_chain = KinematicChain::new(&hsr_model, hsr::BASE_FOOTPRINT, hsr::HAND_PALM).unwrap();
    let (alo, ahi) = (arm_chain.lower.clone(), arm_chain.upper.clone());
    let mut sample_arm = move |rng: &mut ChaCha8Rng| -> Vec<f64> {
        (0..alo.len())
            .map(|i| rng.random_range(alo[i]..=ahi[i]))
            .collect()
    };
    let arm_seed: Vec<f64> = (0..arm_chain.dof())
        .map(|i| 0.0_f64.clamp(arm_chain.lower[i], arm_chain.upper[i]))
        .collect();
    run_ik(
        "IK HSR arm only (base_footprint→hand_palm_link, 5 DoF)",
        &arm_chain,
        IkOptions::default(),
        &mut sample_arm,
        &arm_seed,
        &[],
    );

    // --- IK: 7-DoF arm ---
    let (lo7, hi7) = (arm7_chain.lower.clone(), arm7_chain.upper.clone());
    let mut sample7 = move |rng: &mut ChaCha8Rng| -> Vec<f64> {
        (0..lo7.len())
            .map(|i| rng.random_range(lo7[i]..=hi7[i]))
            .collect()
    };
    let seed7: Vec<f64> = (0..7)
        .map(|i| 0.0_f64.clamp(arm7_chain.lower[i], arm7_chain.upper[i]))
        .collect();
    run_ik(
        "IK arm7 (arm7_link0→arm7_hand_tcp, 7 DoF)",
        &arm7_chain,
        IkOptions::default(),
        &mut sample7,
        &seed7,
        &[],
    );
}

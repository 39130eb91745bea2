//! `jamb ik`: solve a list of pose targets with the IK solver and print one JSON object per
//! case, then a summary, so the solver can be compared with other tools.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use crate::geometry::isometry_from_row_major;
use crate::robot::ik::{IkError, IkOptions, IkSolver, PoseTarget};
use crate::robot::{hsr, KinematicChain, RobotModel};

/// Solve IK for the cases in a JSON file (`[{"target": 4x4 row-major, "seed": [...]?}]`).
#[derive(Debug, clap::Args)]
pub struct IkArgs {
    /// URDF file of the robot.
    #[arg(long)]
    pub urdf: PathBuf,
    /// Base link of the chain (targets are expressed in its frame).
    #[arg(long)]
    pub base: String,
    /// Tip link of the chain.
    #[arg(long)]
    pub tip: String,
    /// JSON file with the cases.
    #[arg(long)]
    pub cases: PathBuf,
    /// Chain joints moved only when the others cannot reach (weighted); those absent from
    /// the chain are ignored.
    #[arg(long, value_delimiter = ',', default_values_t = hsr::BASE_JOINTS.map(String::from))]
    pub base_joints: Vec<String>,
    /// Mobility weight of the base joints once unlocked.
    #[arg(long, default_value_t = hsr::BASE_WEIGHT)]
    pub base_weight: f64,
    /// Attempts with the base joints locked before they are unlocked.
    #[arg(long, default_value_t = hsr::ARM_ONLY_ATTEMPTS)]
    pub arm_only_attempts: usize,
    /// Attempts (seed + random restarts) per case.
    #[arg(long, default_value_t = IkOptions::default().max_attempts)]
    pub max_attempts: usize,
    /// Seed of the restart generator.
    #[arg(long, default_value_t = IkOptions::default().random_seed)]
    pub random_seed: u64,
}

#[derive(Debug, Deserialize)]
struct Case {
    target: [[f64; 4]; 4],
    #[serde(default)]
    seed: Option<Vec<f64>>,
}

#[derive(Debug, Serialize)]
struct CaseResult {
    ok: bool,
    q: Vec<f64>,
    pos_err_m: f64,
    rot_err_rad: f64,
    iterations: usize,
    micros: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

#[derive(Debug, Serialize)]
struct Summary {
    cases: usize,
    solved: usize,
    success_rate: f64,
    median_micros: f64,
    joints: Vec<String>,
}

/// Runs `jamb ik`. Exit code 0 when every case was solved, 1 otherwise.
pub fn run(args: IkArgs) -> anyhow::Result<ExitCode> {
    let model = RobotModel::from_urdf_file(&args.urdf)
        .with_context(|| format!("loading {}", args.urdf.display()))?;
    let chain = KinematicChain::new(&model, &args.base, &args.tip)?;
    let text = std::fs::read_to_string(&args.cases)
        .with_context(|| format!("reading {}", args.cases.display()))?;
    let cases: Vec<Case> =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", args.cases.display()))?;
    let base_joints: Vec<&str> = args.base_joints.iter().map(String::as_str).collect();
    let mut options = IkOptions::whole_body(
        &chain,
        &base_joints,
        args.base_weight,
        args.arm_only_attempts,
    );
    options.max_attempts = args.max_attempts;
    options.random_seed = args.random_seed;
    let mut solver = IkSolver::new(chain.clone(), options)?;

    let mut micros = Vec::with_capacity(cases.len());
    let mut solved = 0;
    for (index, case) in cases.iter().enumerate() {
        let target = isometry_from_row_major(&case.target)
            .with_context(|| format!("case {index}: target"))?;
        let start = Instant::now();
        let result = solver.solve(&PoseTarget { target }, case.seed.as_deref());
        let elapsed = start.elapsed().as_secs_f64() * 1e6;
        micros.push(elapsed);
        let (ok, q, iterations, error) = match result {
            Ok(sol) => (true, sol.q, sol.iterations, None),
            Err(IkError::Unreachable {
                best_q, iterations, ..
            }) => (false, best_q, iterations, Some("IkUnreachable".to_string())),
            Err(e @ IkError::BadSeed(_)) => {
                return Err(anyhow::Error::new(e).context(format!("case {index}")))
            }
            Err(e) => (false, Vec::new(), 0, Some(e.to_string())),
        };
        let (pos_err_m, rot_err_rad) = if q.len() == chain.dof() {
            let pose = chain.forward(&q)?;
            (
                (pose.translation.vector - target.translation.vector).norm(),
                pose.rotation.angle_to(&target.rotation),
            )
        } else {
            (f64::NAN, f64::NAN)
        };
        solved += usize::from(ok);
        let line = CaseResult {
            ok,
            q,
            pos_err_m,
            rot_err_rad,
            iterations,
            micros: elapsed,
            error,
        };
        println!("{}", serde_json::to_string(&line)?);
    }
    micros.sort_by(f64::total_cmp);
    let median_micros = match micros.len() {
        0 => 0.0,
        n if n % 2 == 1 => micros[n / 2],
        n => 0.5 * (micros[n / 2 - 1] + micros[n / 2]),
    };
    let summary = Summary {
        cases: cases.len(),
        solved,
        success_rate: if cases.is_empty() {
            0.0
        } else {
            solved as f64 / cases.len() as f64
        },
        median_micros,
        joints: chain.names.clone(),
    };
    println!("{}", serde_json::json!({ "summary": summary }));
    Ok(if solved == cases.len() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

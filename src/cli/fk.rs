//! `jamb fk`: print the pose of a link for a joint configuration, to check FK against other
//! tools.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::geometry::isometry_to_row_major;
use crate::robot::{KinematicChain, RobotModel};

/// Print the 4x4 pose of a link (row-major) for joint values along the chain to it.
#[derive(Debug, clap::Args)]
pub struct FkArgs {
    /// URDF file of the robot.
    #[arg(long)]
    pub urdf: PathBuf,
    /// Link whose pose is printed.
    #[arg(long)]
    pub tip: String,
    /// Frame the pose is expressed in (default: the URDF's root link).
    #[arg(long)]
    pub base: Option<String>,
    /// Joint values of the chain from base to tip, in chain order (see the error message
    /// for the expected names), comma-separated.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub q: Vec<f64>,
    /// Print a JSON array instead of four text rows.
    #[arg(long)]
    pub json: bool,
}

/// Runs `jamb fk`.
pub fn run(args: FkArgs) -> anyhow::Result<ExitCode> {
    let model = RobotModel::from_urdf_file(&args.urdf)
        .with_context(|| format!("loading {}", args.urdf.display()))?;
    let base = args
        .base
        .clone()
        .unwrap_or_else(|| model.root().name.clone());
    let chain = KinematicChain::new(&model, &base, &args.tip)?;
    chain
        .check(&args.q)
        .with_context(|| format!("chain {base} → {}", args.tip))?;
    let m = isometry_to_row_major(&chain.forward(&args.q)?);
    if args.json {
        println!("{}", serde_json::to_string(&m)?);
    } else {
        for row in m {
            // `+ 0.0` prints −0 as 0.
            println!(
                "{:.12} {:.12} {:.12} {:.12}",
                row[0] + 0.0,
                row[1] + 0.0,
                row[2] + 0.0,
                row[3] + 0.0
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

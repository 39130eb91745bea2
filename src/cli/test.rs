//! `jamb test`: run scenario files (tree tests with mocked leaves).

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::testing::run_scenarios;

use super::palette;

/// Run every scenario file under the paths; ends with `N passed, M failed`.
#[derive(Debug, clap::Args)]
pub struct TestArgs {
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Print the trace of passing scenarios too.
    #[arg(long)]
    pub verbose: bool,
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

pub fn run(args: TestArgs) -> anyhow::Result<ExitCode> {
    let registry = palette::registry(
        args.skills.as_deref(),
        args.paths.first().map(|p| p.as_path()),
    )?;
    let reports = run_scenarios(&args.paths, &registry);
    let mut passed = 0;
    for r in &reports {
        if r.passed {
            passed += 1;
            println!("PASS {}", r.file);
        } else {
            println!("FAIL {}", r.file);
            for p in &r.problems {
                println!("    {p}");
            }
        }
        if !r.passed || args.verbose {
            for line in &r.trace {
                println!("      {line}");
            }
        }
    }
    let failed = reports.len() - passed;
    println!("{passed} passed, {failed} failed");
    Ok(if failed == 0 && !reports.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

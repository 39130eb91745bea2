//! `jamb show`: turn a trace file into a self-contained HTML page.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{anyhow, Context};

use crate::bt::visual::{read_trace, run_page};

/// Draw a run (a `--trace` JSON-lines file) as one HTML page: the tree
/// coloured by outcome with counts and reasons, and a scrubbable timeline.
#[derive(Debug, clap::Args)]
pub struct ShowArgs {
    pub trace: PathBuf,
    /// The page to write (default: the trace's name with .html).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: ShowArgs) -> anyhow::Result<ExitCode> {
    let text = std::fs::read_to_string(&args.trace)
        .with_context(|| format!("cannot read {}", args.trace.display()))?;
    let trace = read_trace(&text).map_err(|e| anyhow!("{}: {e}", args.trace.display()))?;
    let out = args
        .out
        .unwrap_or_else(|| args.trace.with_extension("html"));
    let title = args
        .trace
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("run")
        .to_string();
    std::fs::write(&out, run_page(&title, &trace))
        .with_context(|| format!("cannot write {}", out.display()))?;
    println!(
        "wrote {} ({} nodes, {} events)",
        out.display(),
        trace.nodes.len(),
        trace.events.len()
    );
    Ok(ExitCode::SUCCESS)
}

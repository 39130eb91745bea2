//! `jamb validate`: load and check tree files without running them.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::TreeSet;

use super::palette;

/// Check tree files (kinds, ports, types, subtrees) and report every error.
#[derive(Debug, clap::Args)]
pub struct ValidateArgs {
    /// Tree files to check.
    #[arg(required = true)]
    pub trees: Vec<PathBuf>,
    /// The skill manifests directory (default: ./skills or beside the tree's directory).
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

pub fn run(args: ValidateArgs) -> anyhow::Result<ExitCode> {
    let mut ok = true;
    for path in &args.trees {
        let registry = palette::registry(args.skills.as_deref(), Some(path))?;
        match TreeSet::load_file(path, &registry, None) {
            Ok(set) => {
                let nodes: usize = set.trees.values().map(|t| t.root.count()).sum();
                println!(
                    "ok: {} ({} trees, {nodes} nodes, main {})",
                    path.display(),
                    set.trees.len(),
                    set.main
                );
            }
            Err(errors) => {
                ok = false;
                eprintln!("{errors}");
            }
        }
    }
    Ok(if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

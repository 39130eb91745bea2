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
        // Building each tree (nothing is ticked) runs the checks of node
        // parameters only the builders make: a literal loop queue, a status
        // name, a reason code.
        let checked = TreeSet::load_file(path, &registry, None)
            .map_err(|e| e.to_string())
            .and_then(|set| built(&set).map(|()| set));
        match checked {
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

/// Builds every tree of the set, for its build errors.
fn built(set: &TreeSet) -> Result<(), String> {
    for name in set.trees.keys() {
        set.instantiate(name, Default::default())
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

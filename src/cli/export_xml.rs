//! `jamb export-xml`: write a tree file as BehaviorTree.CPP v4 XML (for Groot2).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::bt::export_xml::{export_xml, IssueKind};

use super::palette;

/// Write a tree file (with the trees it includes) as BehaviorTree.CPP v4 XML
/// with a TreeNodesModel of the skills and trees it uses, for Groot2. What the
/// XML does not keep, or keeps only for jamb, is reported on standard error
/// with its YAML position; the exit status is 3 when something is not kept.
#[derive(Debug, clap::Args)]
pub struct ExportXmlArgs {
    /// The tree file, or the name of a configured tree (`open_door`).
    pub tree: PathBuf,
    /// Write the XML to this file instead of standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// The tree to mark as main_tree_to_execute (default: the file's `main`).
    #[arg(long)]
    pub main: Option<String>,
    /// The skill manifests directory (default: ./skills, beside the tree's directory, or
    /// the built-in manifests).
    #[arg(long)]
    pub skills: Option<PathBuf>,
}

pub fn run(args: ExportXmlArgs) -> anyhow::Result<ExitCode> {
    let Some(set) = palette::load_tree(&args.tree, args.skills.as_deref(), args.main.as_deref())?
    else {
        return Ok(ExitCode::FAILURE);
    };
    let exported = export_xml(&set, &|label| {
        crate::files::read_to_string(std::path::Path::new(label)).ok()
    });
    match &args.output {
        Some(path) => std::fs::write(path, &exported.xml)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => print!("{}", exported.xml),
    }
    for issue in &exported.issues {
        eprintln!("{issue}");
    }
    let lost = exported.issues.iter().any(|i| i.kind == IssueKind::NotKept);
    Ok(if lost {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    })
}

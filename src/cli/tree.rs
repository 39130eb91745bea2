//! `jamb tree`: print a tree file as an indented outline.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::loader::ResolvedNode;
use crate::bt::{PortValue, TreeSet};

use super::palette;

/// Print a tree as an indented outline, subtrees expanded.
#[derive(Debug, clap::Args)]
pub struct TreeArgs {
    /// The tree file, or the name of a configured tree (`open_door`).
    pub tree: PathBuf,
    /// The tree to print (default: the file's main).
    #[arg(long)]
    pub main: Option<String>,
    #[arg(long)]
    pub skills: Option<PathBuf>,
    /// Draw the tree as SVG instead of printing an outline.
    #[arg(long)]
    pub svg: bool,
    /// With --svg: the file to write (default: standard output).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: TreeArgs) -> anyhow::Result<ExitCode> {
    let tree = palette::tree_file(&args.tree)?;
    let registry = palette::registry(args.skills.as_deref(), Some(&tree))?;
    let set = match TreeSet::load_file(&tree, &registry, args.main.as_deref()) {
        Ok(set) => set,
        Err(errors) => {
            eprintln!("{errors}");
            return Ok(ExitCode::FAILURE);
        }
    };
    if args.svg {
        let tree = set.instantiate(&set.main, crate::bt::BuildOptions::default())?;
        let nodes = tree.outline();
        let svg =
            crate::bt::visual::tree_svg(&nodes, &|_| "status-idle".to_string(), &|_| String::new());
        match &args.out {
            Some(path) => std::fs::write(path, svg)?,
            None => print!("{svg}"),
        }
        return Ok(ExitCode::SUCCESS);
    }
    let mut out = String::new();
    outline(&set, &set.main_tree().root, 0, &mut out);
    print!("{}:\n{out}", set.main);
    Ok(ExitCode::SUCCESS)
}

fn describe(node: &ResolvedNode) -> String {
    let mut text = match &node.subtree {
        Some((tree, _)) => format!("SubTree {tree}"),
        None => node.kind.clone(),
    };
    if let Some(name) = &node.name {
        text.push_str(&format!(" \"{name}\""));
    }
    let mut ports: Vec<_> = node.ports.values.iter().collect();
    ports.sort_by(|a, b| a.0.cmp(b.0));
    let written: Vec<String> = ports
        .iter()
        .map(|(k, v)| match v {
            PortValue::Entry(key) => format!("{k}: {{{key}}}"),
            PortValue::Literal(value) => format!("{k}: {value}"),
        })
        .collect();
    if !written.is_empty() {
        text.push_str(&format!("  ({})", written.join(", ")));
    }
    text
}

fn outline(set: &TreeSet, node: &ResolvedNode, depth: usize, out: &mut String) {
    out.push_str(&format!("{}{}\n", "  ".repeat(depth + 1), describe(node)));
    if let Some((tree, _)) = &node.subtree {
        if let Some(t) = set.trees.get(tree) {
            outline(set, &t.root, depth + 1, out);
        }
    }
    for child in &node.children {
        outline(set, child, depth + 1, out);
    }
}

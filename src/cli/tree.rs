//! `jamb tree`: print a tree file as an indented outline.

use std::path::PathBuf;
use std::process::ExitCode;

use crate::bt::loader::ResolvedNode;
use crate::bt::visual::{figure_svg, from_tree_set};
use crate::bt::{PortValue, TreeSet};

use super::palette;

/// Print a tree as an indented outline, subtrees expanded, or draw it as SVG.
#[derive(Debug, clap::Args)]
pub struct TreeArgs {
    /// The tree file, or the name of a configured tree (`open_door`).
    pub tree: PathBuf,
    /// The tree to print (default: the file's main).
    #[arg(long)]
    pub main: Option<String>,
    /// The skill manifests directory (default: ./skills, beside the tree's directory, the
    /// configuration's, or the built-in manifests).
    #[arg(long)]
    pub skills: Option<PathBuf>,
    /// Draw the tree as a self-contained SVG instead of printing an outline:
    /// each subtree drawn once, below the tree that uses it, and each use of it
    /// as a reference box (`→ GraspHandle`).
    #[arg(long)]
    pub svg: bool,
    /// With --svg: draw every subtree instance expanded inline, as a run builds it.
    #[arg(long, requires = "svg")]
    pub expand: bool,
    /// With --svg: the file to write (default: standard output).
    #[arg(long, requires = "svg")]
    pub out: Option<PathBuf>,
}

pub fn run(args: TreeArgs) -> anyhow::Result<ExitCode> {
    let Some(set) = palette::load_tree(&args.tree, args.skills.as_deref(), args.main.as_deref())?
    else {
        return Ok(ExitCode::FAILURE);
    };
    if args.svg {
        let svg = figure_svg(&from_tree_set(&set, args.expand));
        match &args.out {
            Some(path) => std::fs::write(path, svg)
                .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", path.display()))?,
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

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    fn door_svg(tree: &str, expand: bool) -> String {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(tree);
        let registry = palette::registry(None, Some(&path)).unwrap();
        let set = TreeSet::load_file(&path, &registry, None).unwrap();
        figure_svg(&from_tree_set(&set, expand))
    }

    fn size(svg: &str) -> (f64, f64) {
        let doc = roxmltree::Document::parse(svg).unwrap();
        let root = doc.root_element();
        let number = |a: &str| root.attribute(a).unwrap().parse::<f64>().unwrap();
        (number("width"), number("height"))
    }

    #[test]
    fn the_door_trees_are_drawn_a_few_thousand_pixels_at_most() {
        for tree in ["trees/open_door.yaml", "trees/go_through.yaml"] {
            let (w, h) = size(&door_svg(tree, false));
            assert!(w <= 1600.0 && h <= 4000.0, "{tree}: {w} x {h}");
            let (w, h) = size(&door_svg(tree, true));
            assert!(w <= 1600.0 && h <= 6000.0, "{tree} expanded: {w} x {h}");
        }
    }

    #[test]
    fn the_door_tree_draws_each_subtree_once_and_names_its_skills() {
        let svg = door_svg("trees/open_door.yaml", false);
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let headings: Vec<&str> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("heading"))
            .filter_map(|n| n.text())
            .collect();
        assert!(headings[0].starts_with("OpenDoor"), "{headings:?}");
        let grasp = headings
            .iter()
            .filter(|h| h.starts_with("GraspHandle "))
            .count();
        assert_eq!(grasp, 1, "{headings:?}");
        let labels: Vec<&str> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("label"))
            .filter_map(|n| n.text())
            .collect();
        for label in [
            "→ GraspHandle",
            "RecallDoor",
            "Unlatch",
            "FeelCloser",
            "Sequence",
        ] {
            assert!(labels.contains(&label), "{label} in {labels:?}");
        }
    }
}

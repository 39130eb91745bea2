//! jamb trees exported to BehaviorTree.CPP XML and imported again are the
//! same trees: the same structure once loaded, and the same runs of every
//! scenario (statuses, counts, blackboard and the full trace).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use jamb::bt::export_xml::{export_xml, round_trip};
use jamb::bt::loader::{ResolvedNode, ResolvedTree};
use jamb::bt::testing::{run_scenarios, run_scenarios_converted, TreeConvert};
use jamb::bt::{PortValue, Registry, TreeSet};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn registry() -> Registry {
    jamb::cli::palette::registry(Some(&root().join("skills")), None).unwrap()
}

/// Every `.yaml` file under `trees/`, with a main tree for those without one.
fn tree_files() -> Vec<(PathBuf, Option<String>)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "yaml") {
                out.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(&root().join("trees"), &mut files);
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let doc = jamb::bt::yaml::parse_documents(&text).unwrap().remove(0);
            let main = match doc.get("main") {
                Some(_) => None,
                None => doc
                    .get("trees")
                    .and_then(|t| t.as_map())
                    .and_then(|m| m.first())
                    .and_then(|(k, _)| k.as_str().map(str::to_string)),
            };
            (path, main)
        })
        .collect()
}

/// A loaded tree as text that leaves out only where it was written.
fn describe(set: &TreeSet) -> String {
    fn node(n: &ResolvedNode, depth: usize, out: &mut String) {
        let mut ports: Vec<(&String, &PortValue)> = n.ports.values.iter().collect();
        ports.sort_by_key(|(k, _)| *k);
        let conditions: Vec<String> = n
            .conditions
            .iter()
            .map(|(k, s)| format!("{}={}", k.key(), s.source))
            .collect();
        out.push_str(&format!(
            "{}{} {:?} {:?} {:?} {:?} {:?}\n",
            "  ".repeat(depth),
            n.kind,
            n.name,
            n.category,
            n.subtree,
            conditions,
            ports
        ));
        for c in &n.children {
            node(c, depth + 1, out);
        }
    }
    fn tree(t: &ResolvedTree, out: &mut String) {
        out.push_str(&format!("tree {} {:?}\n", t.name, t.description));
        for p in &t.ports {
            out.push_str(&format!(
                "  port {} {:?} {} {:?} {:?}\n",
                p.name, p.direction, p.ty, p.default, p.description
            ));
        }
        node(&t.root, 1, out);
    }
    let mut out = format!("main {}\n", set.main);
    for t in set.trees.values() {
        tree(t, &mut out);
    }
    out
}

#[test]
fn every_tree_file_comes_back_as_the_same_tree() {
    let registry = registry();
    let files = tree_files();
    assert!(files.len() >= 8, "found {} tree files", files.len());
    for (path, main) in &files {
        let set =
            TreeSet::load_file(path, &registry, main.as_deref()).unwrap_or_else(|e| panic!("{e}"));
        let back = round_trip(&set).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(describe(&back), describe(&set), "{}", path.display());
    }
}

#[test]
fn comments_come_back_through_import() {
    let registry = registry();
    let path = root().join("trees/open_door.yaml");
    let set = TreeSet::load_file(&path, &registry, None).unwrap();
    let exported = export_xml(&set, &|label| std::fs::read_to_string(label).ok());
    let imported = jamb::bt::import_xml::import_xml(&exported.xml).unwrap();
    let original = std::fs::read_to_string(&path).unwrap();
    for line in original
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with('#'))
    {
        assert!(
            imported.yaml.lines().any(|l| l.trim() == line),
            "comment lost: {line}"
        );
    }
}

#[test]
fn every_scenario_runs_the_same_on_the_round_tripped_tree() {
    let registry = registry();
    let scenarios = [root().join("tests/scenarios")];
    let original = run_scenarios(&scenarios, &registry);
    let convert: TreeConvert = Arc::new(round_trip);
    let converted = run_scenarios_converted(&scenarios, &registry, convert);
    assert!(original.len() >= 70, "found {} scenarios", original.len());
    assert_eq!(original.len(), converted.len());
    for (a, b) in original.iter().zip(&converted) {
        assert!(a.passed, "{}: {:?}", a.file, a.problems);
        assert!(
            b.passed,
            "{} after the XML round trip: {:?}",
            b.file, b.problems
        );
        assert!(!a.trace.is_empty(), "{}: no trace to compare", a.file);
        assert_eq!(a.trace, b.trace, "{}: the runs differ", a.file);
    }
}

#[test]
fn the_cli_writes_xml_and_reports_on_stderr() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_jamb"))
        .current_dir(root())
        .args(["export-xml", "trees/open_door.yaml"])
        .output()
        .unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stdout.starts_with("<?xml"), "{stdout}");
    assert!(roxmltree::Document::parse(&stdout).is_ok());
    assert!(
        stderr.contains("trees/open_door.yaml:9:1: not kept: `include: [lib/idioms.yaml]`"),
        "{stderr}"
    );
    assert!(stderr.contains("jamb only"), "{stderr}");
    assert_eq!(out.status.code(), Some(3), "the include is not kept");
}

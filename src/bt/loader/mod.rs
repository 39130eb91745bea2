//! Loading tree files: parse with positions, check everything against the
//! registry before anything runs, report every problem with
//! `file:line:column`, then build runnable trees.

mod ast;
mod build;
mod document;
mod error;
mod parse_node;
mod resolved;
mod validate;

pub(crate) use validate::split_location;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

pub use ast::{Arg, TreePort};
pub use build::{BuildError, LeafOverride, OverrideArgs};
pub use error::{did_you_mean, suggest, LoadError, LoadErrors};
pub use resolved::{ResolvedNode, ResolvedTree};

use super::blackboard::Blackboard;
use super::clock::{Clock, SystemClock};
use super::ports::Value;
use super::registry::{Category, Registry};
use super::tree::Tree;
use super::yaml::{Mark, YamlNode};
use ast::TreeDef;
use document::RawSet;
use error::Diagnostics;
use parse_node::{Kinds, NodeParser};
use validate::{check_cycles, check_subtree_names, Validator};

/// A validated set of trees (a file and everything it includes).
#[derive(Clone)]
pub struct TreeSet {
    pub files: Vec<String>,
    pub trees: BTreeMap<String, ResolvedTree>,
    /// The tree to run: `main:`, the override, or the only tree.
    pub main: String,
    registry: Registry,
}

/// Options for building a runnable tree.
#[derive(Default)]
pub struct BuildOptions<'a> {
    /// The root scope; a new one when `None`.
    pub blackboard: Option<Arc<Blackboard>>,
    /// The tree clock; the system clock when `None`.
    pub clock: Option<Arc<dyn Clock>>,
    /// Replaces leaves, e.g. by mocks.
    pub leaf_override: Option<&'a LeafOverride>,
}

impl TreeSet {
    /// Loads and validates a tree file and its includes. `main` overrides the
    /// file's `main:`.
    pub fn load_file(
        path: &Path,
        registry: &Registry,
        main: Option<&str>,
    ) -> Result<TreeSet, LoadErrors> {
        let mut diag = Diagnostics::default();
        let mut raw = RawSet::default();
        raw.read_file(path, true, &mut diag);
        Self::finish(raw, registry, main, diag)
    }

    /// Loads an already parsed document (e.g. a scenario's `inline:` tree);
    /// `dir` resolves its includes.
    pub fn load_document(
        doc: &YamlNode,
        label: &str,
        dir: &Path,
        registry: &Registry,
        main: Option<&str>,
    ) -> Result<TreeSet, LoadErrors> {
        let mut diag = Diagnostics::default();
        let mut raw = RawSet::default();
        raw.read_document(doc, label, dir, true, &mut diag);
        Self::finish(raw, registry, main, diag)
    }

    /// Loads a tree document from text.
    pub fn load_str(
        text: &str,
        label: &str,
        registry: &Registry,
        main: Option<&str>,
    ) -> Result<TreeSet, LoadErrors> {
        match super::yaml::parse_documents(text) {
            Ok(docs) => match docs.first() {
                Some(doc) => Self::load_document(doc, label, Path::new("."), registry, main),
                None => Err(LoadErrors(vec![LoadError {
                    file: label.into(),
                    mark: Mark::default(),
                    message: "the document is empty".into(),
                }])),
            },
            Err(e) => Err(LoadErrors(vec![LoadError {
                file: label.into(),
                mark: e.mark,
                message: format!("YAML syntax error: {}", e.message),
            }])),
        }
    }

    fn finish(
        raw: RawSet,
        registry: &Registry,
        main: Option<&str>,
        mut diag: Diagnostics,
    ) -> Result<TreeSet, LoadErrors> {
        let tree_names: Vec<&str> = raw.trees.iter().map(|t| t.name.as_str()).collect();
        // A tree named like a node kind would be called as that kind by
        // `Name:` and as the tree by `SubTree: {id: Name}`; BehaviorTree.CPP
        // refuses the name too. A mock's open declaration does not count.
        for t in &raw.trees {
            if registry.spec(&t.name).is_some_and(|s| !s.open_ports) {
                diag.error(
                    &raw.files[t.file],
                    t.mark,
                    format!(
                        "tree '{}' has the name of a node kind; give the tree another name",
                        t.name
                    ),
                );
            }
        }
        let mut all_names: Vec<&str> = registry.specs().map(|s| s.kind.as_str()).collect();
        all_names.extend(tree_names.iter().copied());
        // A tree's name is a subtree node, unless a real kind has that name
        // (a mock's open declaration does not count).
        let category = |kind: &str| -> Option<Category> {
            match registry.spec(kind) {
                Some(spec) if !(spec.open_ports && tree_names.contains(&kind)) => {
                    Some(spec.category)
                }
                _ if tree_names.contains(&kind) => Some(Category::SubTree),
                _ => None,
            }
        };
        let has_port = |kind: &str, port: &str| {
            registry
                .spec(kind)
                .is_some_and(|s| s.find_port(port).is_some())
        };
        let mut defs: BTreeMap<String, TreeDef> = BTreeMap::new();
        for t in &raw.trees {
            let parser = NodeParser {
                kinds: Kinds {
                    category: &category,
                    has_port: &has_port,
                    names: &all_names,
                },
                label: &raw.files[t.file],
                file: t.file,
                tree: &t.name,
            };
            if let Some(root) = parser.parse(&t.root, &mut diag) {
                defs.insert(
                    t.name.clone(),
                    TreeDef {
                        name: t.name.clone(),
                        file: t.file,
                        mark: t.mark,
                        description: t.description.clone(),
                        ports: t.ports.clone(),
                        root,
                    },
                );
            }
        }
        let validator = Validator {
            registry,
            trees: &defs,
            files: &raw.files,
        };
        let mut trees = BTreeMap::new();
        for def in defs.values() {
            if let Some(t) = validator.tree(def, &mut diag) {
                trees.insert(t.name.clone(), t);
            }
        }
        check_cycles(&trees, &mut diag);
        check_subtree_names(&trees, &mut diag);
        let entry = raw.files.first().cloned().unwrap_or_default();
        let chosen = match (main, &raw.main) {
            (Some(m), _) => Some((m.to_string(), entry.clone(), Mark::default())),
            (None, Some((m, file, mark))) => Some((m.clone(), raw.files[*file].clone(), *mark)),
            (None, None) => None,
        };
        let main = match chosen {
            Some((name, file, mark)) => {
                if !tree_names.contains(&name.as_str()) {
                    diag.error(
                        &file,
                        mark,
                        format!(
                            "main tree '{name}' is not defined{}",
                            did_you_mean(&name, tree_names.iter().copied())
                        ),
                    );
                }
                name
            }
            None if tree_names.len() == 1 => tree_names[0].to_string(),
            None if tree_names.is_empty() => {
                diag.error(&entry, Mark::default(), "no trees: the file needs `trees:`");
                String::new()
            }
            None => {
                diag.error(
                    &entry,
                    Mark::default(),
                    format!(
                        "missing `main:`: the file defines {} trees ({}); say which one runs",
                        tree_names.len(),
                        tree_names.join(", ")
                    ),
                );
                String::new()
            }
        };
        diag.into_result(TreeSet {
            files: raw.files,
            trees,
            main,
            registry: registry.clone(),
        })
    }

    pub fn registry(&self) -> &Registry {
        &self.registry
    }

    pub fn main_tree(&self) -> &ResolvedTree {
        &self.trees[&self.main]
    }

    /// Checks parameters for a tree's ports and converts text values (from a
    /// command line) to the ports' types. Unknown names are errors.
    pub fn check_params(
        &self,
        tree: &str,
        params: &[(String, Value)],
    ) -> Result<Vec<(String, Value)>, String> {
        let t = self
            .trees
            .get(tree)
            .ok_or_else(|| format!("unknown tree '{tree}'"))?;
        let mut out = Vec::new();
        for (name, value) in params {
            let Some(port) = t.ports.iter().find(|p| &p.name == name) else {
                let names: Vec<&str> = t.ports.iter().map(|p| p.name.as_str()).collect();
                return Err(format!(
                    "tree '{tree}' has no port '{name}'{}; its ports are: {}",
                    did_you_mean(name, names.iter().copied()),
                    if names.is_empty() {
                        "(none)".to_string()
                    } else {
                        names.join(", ")
                    }
                ));
            };
            let converted = match value {
                Value::String(text) => {
                    let node = YamlNode {
                        kind: super::yaml::YamlKind::Scalar {
                            text: text.clone(),
                            plain: true,
                        },
                        mark: Mark::default(),
                    };
                    port.ty
                        .literal(&node)
                        .map_err(|e| format!("parameter '{name}': {e}"))?
                }
                other if port.ty.accepts(other) => other.clone(),
                other => {
                    return Err(format!(
                        "parameter '{name}' expects {}, got {other}",
                        port.ty
                    ))
                }
            };
            out.push((name.clone(), converted));
        }
        Ok(out)
    }

    /// Builds a runnable instance of a tree (usually [`TreeSet::main`]).
    pub fn instantiate(&self, tree: &str, options: BuildOptions<'_>) -> Result<Tree, BuildError> {
        let blackboard = options.blackboard.unwrap_or_default();
        let clock = options
            .clock
            .unwrap_or_else(|| Arc::new(SystemClock::new()));
        let mut builder = build::Builder {
            enums: Arc::new(self.registry.enums()),
            registry: &self.registry,
            trees: &self.trees,
            clock: clock.clone(),
            leaf_override: options.leaf_override,
            next_id: 0,
        };
        let root = builder.tree(tree, &blackboard, tree, true)?;
        Ok(Tree::new(root, blackboard, clock))
    }
}

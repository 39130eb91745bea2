//! Reading tree files: `main`, `trees` and `include`, following includes.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::bt::ports::{entry_reference, PortDirection, PortType};
use crate::bt::yaml::{parse_documents, Mark, YamlKind, YamlNode};

use super::ast::TreePort;
use super::error::{did_you_mean, Diagnostics};

/// A tree as found in a file, before its nodes are parsed.
pub struct RawTree {
    pub name: String,
    pub file: usize,
    /// Where the tree's name is written.
    pub mark: Mark,
    pub description: String,
    pub ports: Vec<TreePort>,
    pub root: YamlNode,
}

/// Everything read from a file and its includes.
#[derive(Default)]
pub struct RawSet {
    pub files: Vec<String>,
    pub trees: Vec<RawTree>,
    pub main: Option<(String, usize, Mark)>,
    seen: HashSet<PathBuf>,
}

const TOP_KEYS: [&str; 3] = ["main", "trees", "include"];

impl RawSet {
    /// Reads a file (and what it includes) by path.
    pub fn read_file(&mut self, path: &Path, is_entry: bool, diag: &mut Diagnostics) {
        let label = path.display().to_string();
        let canonical = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        if !self.seen.insert(canonical) {
            return;
        }
        let text = match crate::files::read_to_string(path) {
            Ok(t) => t,
            Err(e) => {
                diag.error(&label, Mark::default(), format!("cannot read file: {e}"));
                return;
            }
        };
        let docs = match parse_documents(&text) {
            Ok(d) => d,
            Err(e) => {
                diag.error(&label, e.mark, format!("YAML syntax error: {}", e.message));
                return;
            }
        };
        let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        match docs.into_iter().next() {
            Some(doc) => self.read_document(&doc, &label, &dir, is_entry, diag),
            None => diag.error(&label, Mark::default(), "the file is empty"),
        }
    }

    /// Reads one parsed document; `dir` resolves its includes.
    pub fn read_document(
        &mut self,
        doc: &YamlNode,
        label: &str,
        dir: &Path,
        is_entry: bool,
        diag: &mut Diagnostics,
    ) {
        let file = self.files.len();
        self.files.push(label.to_string());
        let Some(entries) = doc.as_map() else {
            diag.error(
                label,
                doc.mark,
                "a tree file is a mapping with `trees:` (and optional `main:`, `include:`)",
            );
            return;
        };
        for (key, value) in entries {
            match key.as_str() {
                Some("main") => match value.as_str() {
                    Some(name) if !value.is_null() => {
                        if is_entry {
                            self.main = Some((name.to_string(), file, value.mark));
                        }
                    }
                    _ => diag.error(label, value.mark, "`main` must be the name of a tree"),
                },
                Some("trees") => self.read_trees(value, file, label, diag),
                Some("include") => {
                    let items: Vec<&YamlNode> = match &value.kind {
                        YamlKind::Seq(items) => items.iter().collect(),
                        YamlKind::Scalar { .. } => vec![value],
                        YamlKind::Map(_) => {
                            diag.error(label, value.mark, "`include` is a list of file paths");
                            continue;
                        }
                    };
                    for item in items {
                        match item.as_str() {
                            Some(rel) if !item.is_null() => {
                                let rel = Path::new(rel);
                                let path = if crate::files::is_builtin(rel) {
                                    crate::files::tidy(rel.to_path_buf())
                                } else {
                                    crate::files::tidy(dir.join(rel))
                                };
                                if !crate::files::is_file(&path) {
                                    diag.error(
                                        label,
                                        item.mark,
                                        format!(
                                            "included file '{}' does not exist",
                                            path.display()
                                        ),
                                    );
                                    continue;
                                }
                                self.read_file(&path, false, diag);
                            }
                            _ => diag.error(label, item.mark, "an include is a file path"),
                        }
                    }
                }
                Some(other) => diag.error(
                    label,
                    key.mark,
                    format!(
                        "unknown top-level key '{other}'{}; expected main, trees or include",
                        did_you_mean(other, TOP_KEYS)
                    ),
                ),
                None => diag.error(label, key.mark, "top-level keys are names"),
            }
        }
    }

    fn read_trees(&mut self, value: &YamlNode, file: usize, label: &str, diag: &mut Diagnostics) {
        let Some(entries) = value.as_map() else {
            diag.error(
                label,
                value.mark,
                "`trees` maps tree names to `{ports:, root:}`",
            );
            return;
        };
        for (key, body) in entries {
            let Some(name) = key.as_str().filter(|_| !key.is_null()) else {
                diag.error(label, key.mark, "a tree name must be text");
                continue;
            };
            if let Some(other) = self.trees.iter().find(|t| t.name == name) {
                diag.error(
                    label,
                    key.mark,
                    format!(
                        "tree '{name}' is defined twice (also in {})",
                        self.files[other.file]
                    ),
                );
                continue;
            }
            let Some(fields) = body.as_map() else {
                diag.error(
                    label,
                    body.mark,
                    format!("tree '{name}' must be a mapping with `root:` (and optional `ports:`)"),
                );
                continue;
            };
            let mut root = None;
            let mut ports = Vec::new();
            let mut description = String::new();
            for (k, v) in fields {
                match k.as_str() {
                    Some("root") => root = Some(v.clone()),
                    Some("ports") => ports = read_tree_ports(v, label, diag),
                    Some("description") => match v.as_str() {
                        Some(text) if !v.is_null() => description = text.to_string(),
                        _ if v.is_null() => {}
                        _ => diag.error(label, v.mark, "a tree's `description` is text"),
                    },
                    Some(other) => diag.error(label, k.mark, format!(
                        "unknown key '{other}' in tree '{name}'{}; expected root, ports or description",
                        did_you_mean(other, ["root", "ports", "description"])
                    )),
                    None => diag.error(label, k.mark, "keys are names"),
                }
            }
            match root {
                Some(root) => self.trees.push(RawTree {
                    name: name.to_string(),
                    file,
                    mark: key.mark,
                    description,
                    ports,
                    root,
                }),
                None => diag.error(label, key.mark, format!("tree '{name}' has no `root:`")),
            }
        }
    }
}

const PORT_KEYS: [&str; 4] = ["type", "default", "description", "direction"];

/// `ports: { a: literal-default, b: {type: float, default: 1.0, description: ...} }`.
fn read_tree_ports(value: &YamlNode, label: &str, diag: &mut Diagnostics) -> Vec<TreePort> {
    let mut ports = Vec::new();
    if value.is_null() {
        return ports;
    }
    let Some(entries) = value.as_map() else {
        diag.error(
            label,
            value.mark,
            "`ports` maps port names to defaults or to {type, default, description}",
        );
        return ports;
    };
    for (key, spec) in entries {
        let Some(name) = key.as_str() else {
            diag.error(label, key.mark, "a port name must be text");
            continue;
        };
        let full_form = spec.as_map().is_some_and(|m| {
            !m.is_empty()
                && m.iter()
                    .all(|(k, _)| k.as_str().is_some_and(|k| PORT_KEYS.contains(&k)))
        });
        let port = if full_form {
            let ty = spec
                .get("type")
                .and_then(|t| t.as_str())
                .map(PortType::parse)
                .unwrap_or_default();
            let default = match spec.get("default") {
                Some(d) if d.as_str().and_then(|t| entry_reference(t, name)).is_some() => {
                    Some(d.to_value())
                }
                Some(d) if !d.is_null() => match ty.literal(d) {
                    Ok(v) => Some(v),
                    Err(e) => {
                        diag.error(label, d.mark, format!("default of port '{name}': {e}"));
                        None
                    }
                },
                _ => None,
            };
            let description = spec
                .get("description")
                .and_then(|d| d.as_str())
                .unwrap_or_default()
                .to_string();
            let direction = match spec.get("direction").and_then(|d| d.as_str()) {
                None => PortDirection::Input,
                Some("input") => PortDirection::Input,
                Some("output") => PortDirection::Output,
                Some("inout" | "in_out") => PortDirection::Inout,
                Some(other) => {
                    let mark = spec.get("direction").map_or(key.mark, |d| d.mark);
                    diag.error(
                        label,
                        mark,
                        format!(
                            "direction of port '{name}' is input, output or inout, not '{other}'"
                        ),
                    );
                    PortDirection::Input
                }
            };
            TreePort {
                name: name.to_string(),
                direction,
                ty,
                default,
                description,
                mark: key.mark,
            }
        } else {
            let default = (!spec.is_null()).then(|| spec.to_value());
            let ty = match &default {
                Some(serde_json::Value::Bool(_)) => PortType::Bool,
                Some(serde_json::Value::Number(n)) if n.is_i64() => PortType::Int,
                Some(serde_json::Value::Number(_)) => PortType::Float,
                Some(serde_json::Value::String(_)) => PortType::String,
                _ => PortType::Any,
            };
            TreePort {
                name: name.to_string(),
                direction: PortDirection::Input,
                ty,
                default,
                description: String::new(),
                mark: key.mark,
            }
        };
        ports.push(port);
    }
    ports
}

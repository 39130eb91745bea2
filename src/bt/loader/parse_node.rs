//! Turning a node's YAML into a [`NodeDef`], by the shape its kind's
//! category expects:
//!
//! - control: `Kind: [children]` or `Kind: {name:, children: [...], param: ...}`
//! - decorator: `Kind: {param: ..., child: NODE}`, `Kind: NODE` or `Kind: LeafName`
//! - leaf or subtree: `Kind: {port: value, name: ...}`, `Kind:` or a bare `Kind`

use crate::bt::registry::Category;
use crate::bt::yaml::{YamlKind, YamlNode};

use super::ast::{Arg, NodeDef};
use super::error::{did_you_mean, Diagnostics};

/// What the parser needs to know about kinds.
pub struct Kinds<'a> {
    pub category: &'a dyn Fn(&str) -> Option<Category>,
    /// Whether a kind declares a port (or parameter) of that name.
    pub has_port: &'a dyn Fn(&str, &str) -> bool,
    pub names: &'a [&'a str],
}

pub struct NodeParser<'a> {
    pub kinds: Kinds<'a>,
    pub label: &'a str,
    pub file: usize,
    /// The tree being parsed: never suggested for its own nodes (a cycle).
    pub tree: &'a str,
}

impl NodeParser<'_> {
    pub fn parse(&self, yaml: &YamlNode, diag: &mut Diagnostics) -> Option<NodeDef> {
        let (kind, kind_mark, body) = match &yaml.kind {
            YamlKind::Scalar { text, .. } if !yaml.is_null() => (text.as_str(), yaml.mark, None),
            YamlKind::Map(entries) if entries.len() == 1 => {
                let (k, v) = &entries[0];
                match k.as_str() {
                    Some(kind) => (kind, k.mark, Some(v)),
                    None => {
                        diag.error(self.label, k.mark, "a node kind must be a name");
                        return None;
                    }
                }
            }
            YamlKind::Map(entries) if entries.is_empty() => {
                diag.error(self.label, yaml.mark, "empty node: write `Kind: body`");
                return None;
            }
            YamlKind::Map(entries) => {
                let keys: Vec<&str> = entries.iter().filter_map(|(k, _)| k.as_str()).collect();
                diag.error(
                    self.label,
                    yaml.mark,
                    format!(
                        "a node is a one-key mapping `Kind: body`, found keys {} (is a `- ` or an indent missing?)",
                        keys.join(", ")
                    ),
                );
                return None;
            }
            _ => {
                diag.error(
                    self.label,
                    yaml.mark,
                    format!(
                        "expected a node (`Kind: body` or `Kind`), found {}",
                        yaml.shape()
                    ),
                );
                return None;
            }
        };
        let mut node = NodeDef {
            kind: kind.to_string(),
            name: None,
            file: self.file,
            mark: kind_mark,
            args: Vec::new(),
            children: Vec::new(),
            written_children: 0,
        };
        let Some(category) = (self.kinds.category)(kind) else {
            diag.error(
                self.label,
                kind_mark,
                format!(
                    "unknown node kind '{kind}'{}",
                    did_you_mean(
                        kind,
                        self.kinds.names.iter().copied().filter(|n| *n != self.tree)
                    )
                ),
            );
            return None;
        };
        match category {
            Category::Control { .. } => self.control_body(&mut node, body, diag),
            Category::Decorator => self.decorator_body(&mut node, body, diag),
            Category::Leaf | Category::SubTree => self.leaf_body(&mut node, body, diag),
        }
        Some(node)
    }

    fn control_body(&self, node: &mut NodeDef, body: Option<&YamlNode>, diag: &mut Diagnostics) {
        match body.map(|b| &b.kind) {
            Some(YamlKind::Seq(items)) => self.parse_children(node, items, diag),
            Some(YamlKind::Map(entries)) => {
                let mut saw_children = false;
                for (k, v) in entries {
                    match k.as_str() {
                        Some("children") => {
                            saw_children = true;
                            match v.as_seq() {
                                Some(items) => self.parse_children(node, items, diag),
                                None => {
                                    diag.error(self.label, v.mark, "`children` is a list of nodes")
                                }
                            }
                        }
                        _ => self.arg(node, k, v, diag),
                    }
                }
                if !saw_children {
                    diag.error(
                        self.label,
                        node.mark,
                        format!("{} needs `children: [...]`", node.kind),
                    );
                }
            }
            _ => diag.error(
                self.label,
                node.mark,
                format!(
                    "{} is a control node: give it a list of children",
                    node.kind
                ),
            ),
        }
    }

    fn decorator_body(&self, node: &mut NodeDef, body: Option<&YamlNode>, diag: &mut Diagnostics) {
        let Some(body) = body.filter(|b| !b.is_null()) else {
            diag.error(
                self.label,
                node.mark,
                format!("{} is a decorator: it needs a child", node.kind),
            );
            return;
        };
        // `{child: ..., params}` unless the body is one key that is neither
        // `name` nor a parameter: then the body is the child node itself.
        let explicit = body.as_map().is_some_and(|m| {
            m.len() != 1
                || m.iter().any(|(k, _)| {
                    k.as_str().is_some_and(|k| {
                        k == "child" || k == "name" || (self.kinds.has_port)(&node.kind, k)
                    })
                })
        });
        if !explicit {
            if let Some(child) = self.parse(body, diag) {
                node.children.push(child);
            }
            return;
        }
        let mut saw_child = false;
        for (k, v) in body.as_map().unwrap_or_default() {
            if k.as_str() == Some("child") {
                saw_child = true;
                if let Some(child) = self.parse(v, diag) {
                    node.children.push(child);
                }
            } else {
                self.arg(node, k, v, diag);
            }
        }
        if !saw_child {
            diag.error(
                self.label,
                node.mark,
                format!("{} is a decorator: it needs `child:`", node.kind),
            );
        }
    }

    fn leaf_body(&self, node: &mut NodeDef, body: Option<&YamlNode>, diag: &mut Diagnostics) {
        match body {
            None => {}
            Some(b) if b.is_null() => {}
            Some(b) => match &b.kind {
                YamlKind::Map(entries) => {
                    for (k, v) in entries {
                        self.arg(node, k, v, diag);
                    }
                }
                YamlKind::Seq(_) => diag.error(
                    self.label,
                    b.mark,
                    format!("{} is a leaf: it takes ports, not children", node.kind),
                ),
                YamlKind::Scalar { .. } => diag.error(
                    self.label,
                    b.mark,
                    format!(
                        "{} takes a mapping of ports, e.g. `{}: {{port: value}}`",
                        node.kind, node.kind
                    ),
                ),
            },
        }
    }

    fn parse_children(&self, node: &mut NodeDef, items: &[YamlNode], diag: &mut Diagnostics) {
        node.written_children += items.len();
        node.children = items
            .iter()
            .filter_map(|item| self.parse(item, diag))
            .collect();
    }

    fn arg(&self, node: &mut NodeDef, key: &YamlNode, value: &YamlNode, diag: &mut Diagnostics) {
        let Some(name) = key.as_str().filter(|_| !key.is_null()) else {
            diag.error(self.label, key.mark, "a port name must be text");
            return;
        };
        if name == "name" {
            match value.as_str() {
                Some(n) if !value.is_null() => node.name = Some(n.to_string()),
                _ => diag.error(self.label, value.mark, "`name` must be text"),
            }
            return;
        }
        if node.args.iter().any(|a| a.name == name) {
            diag.error(
                self.label,
                key.mark,
                format!("port '{name}' is given twice"),
            );
            return;
        }
        node.args.push(Arg {
            name: name.to_string(),
            mark: key.mark,
            value: value.clone(),
        });
    }
}

//! Conversion of BehaviorTree.CPP v4 XML trees into jamb's YAML.
//!
//! Trees (`<BehaviorTree ID>`), the main tree (`main_tree_to_execute`),
//! built-in nodes (with the v3 spellings BehaviorTree.CPP still accepts),
//! `<SubTree ID>` with port remapping and `_autoremap`, pre/post conditions,
//! scripts, and custom leaves (`<Name/>` or `<Action ID="Name"/>`) are
//! converted. Subtree ports come from `<TreeNodesModel>` when present and
//! otherwise from the remappings written at the call sites. Anything that
//! cannot be converted is reported with its XML line; the rest is kept.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use roxmltree::{Document, Node};

/// Something in the XML that was not converted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportIssue {
    pub line: u32,
    pub message: String,
}

/// The converted YAML and what could not be converted.
#[derive(Debug, Clone)]
pub struct Imported {
    pub yaml: String,
    pub issues: Vec<ImportIssue>,
}

const CONTROLS: [(&str, &str); 11] = [
    ("Sequence", "Sequence"),
    ("SequenceWithMemory", "SequenceWithMemory"),
    ("SequenceStar", "SequenceWithMemory"),
    ("ReactiveSequence", "ReactiveSequence"),
    ("Fallback", "Fallback"),
    ("ReactiveFallback", "ReactiveFallback"),
    ("Parallel", "Parallel"),
    ("ParallelAll", "ParallelAll"),
    ("IfThenElse", "IfThenElse"),
    ("WhileDoElse", "WhileDoElse"),
    ("AsyncSequence", "Sequence"),
];

const DECORATORS: [(&str, &str); 11] = [
    ("Inverter", "Inverter"),
    ("ForceSuccess", "ForceSuccess"),
    ("ForceFailure", "ForceFailure"),
    ("RetryUntilSuccessful", "RetryUntilSuccessful"),
    ("RetryUntilSuccesful", "RetryUntilSuccessful"),
    ("Repeat", "Repeat"),
    ("Timeout", "Timeout"),
    ("Delay", "Delay"),
    ("RunOnce", "RunOnce"),
    ("KeepRunningUntilFailure", "KeepRunningUntilFailure"),
    ("SubTreePlus", "SubTree"),
];

/// BehaviorTree.CPP nodes with no jamb equivalent yet.
const UNSUPPORTED: [&str; 12] = [
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "Precondition",
    "LoopInt",
    "LoopDouble",
    "LoopString",
    "LoopBool",
    "SkipUnlessUpdated",
    "WaitValueUpdate",
];

/// v3 attribute names of built-in nodes and their v4 names.
const RENAMED_ATTRIBUTES: [(&str, &str, &str); 2] = [
    ("Parallel", "success_threshold", "success_count"),
    ("Parallel", "failure_threshold", "failure_count"),
];

struct Converter<'a> {
    doc: &'a Document<'a>,
    issues: Vec<ImportIssue>,
    /// Ports of each subtree: from the model, or from call-site remappings.
    subtree_ports: BTreeMap<String, BTreeSet<String>>,
}

/// Converts a BehaviorTree.CPP XML document.
pub fn import_xml(text: &str) -> Result<Imported, ImportIssue> {
    let doc = Document::parse(text).map_err(|e| ImportIssue {
        line: e.pos().row,
        message: format!("XML error: {e}"),
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "root" {
        return Err(ImportIssue {
            line: 1,
            message: format!("expected <root>, found <{}>", root.tag_name().name()),
        });
    }
    let mut c = Converter {
        doc: &doc,
        issues: Vec::new(),
        subtree_ports: BTreeMap::new(),
    };
    c.collect_subtree_ports(root);
    let trees: Vec<Node> = root
        .children()
        .filter(|n| n.has_tag_name("BehaviorTree"))
        .collect();
    if trees.is_empty() {
        return Err(ImportIssue {
            line: 1,
            message: "no <BehaviorTree> in the file".into(),
        });
    }
    let mut out = String::new();
    let _ = writeln!(out, "# Converted from BehaviorTree.CPP XML.");
    let main = root
        .attribute("main_tree_to_execute")
        .map(str::to_string)
        .or_else(|| {
            (trees.len() == 1).then(|| trees[0].attribute("ID").unwrap_or("Main").to_string())
        });
    if let Some(main) = &main {
        let _ = writeln!(out, "main: {}", scalar(main));
    }
    out.push_str("trees:\n");
    for tree in &trees {
        let id = tree.attribute("ID").unwrap_or("Main");
        let _ = writeln!(out, "  {}:", scalar(id));
        if let Some(ports) = self_ports(&c, id) {
            out.push_str("    ports:\n");
            for p in ports {
                let _ = writeln!(out, "      {}: null", scalar(p));
            }
        }
        let children: Vec<Node> = tree.children().filter(|n| n.is_element()).collect();
        match children.as_slice() {
            [only] => {
                out.push_str("    root:\n");
                c.node(*only, 6, false, &mut out);
            }
            _ => {
                c.issue(
                    *tree,
                    format!(
                        "tree '{id}' must have exactly one root node, has {}",
                        children.len()
                    ),
                );
                out.push_str("    root: AlwaysFailure\n");
            }
        }
    }
    for other in root.children().filter(|n| n.is_element()) {
        let name = other.tag_name().name();
        if !matches!(name, "BehaviorTree" | "TreeNodesModel" | "include") {
            c.issue(other, format!("<{name}> is not converted"));
        }
        if name == "include" {
            c.issue(other, "<include> is not converted: convert the included file and list it under `include:`".into());
        }
    }
    Ok(Imported {
        yaml: out,
        issues: c.issues,
    })
}

fn self_ports<'b>(c: &'b Converter<'_>, id: &str) -> Option<&'b BTreeSet<String>> {
    c.subtree_ports.get(id).filter(|p| !p.is_empty())
}

const SPECIAL_ATTRIBUTES: [&str; 3] = ["ID", "name", "_autoremap"];

impl Converter<'_> {
    fn issue(&mut self, node: Node, message: String) {
        let line = self.doc.text_pos_at(node.range().start).row;
        self.issues.push(ImportIssue { line, message });
    }

    fn collect_subtree_ports(&mut self, root: Node) {
        for model in root.children().filter(|n| n.has_tag_name("TreeNodesModel")) {
            for decl in model.children().filter(|n| n.has_tag_name("SubTree")) {
                if let Some(id) = decl.attribute("ID") {
                    let ports = self.subtree_ports.entry(id.to_string()).or_default();
                    for p in decl.children().filter(|n| n.is_element()) {
                        if let Some(name) = p.attribute("name") {
                            ports.insert(name.to_string());
                        }
                    }
                }
            }
        }
        for node in root.descendants().filter(|n| n.has_tag_name("SubTree")) {
            if node
                .parent()
                .is_some_and(|p| p.has_tag_name("TreeNodesModel"))
            {
                continue;
            }
            if let Some(id) = node.attribute("ID") {
                let ports = self.subtree_ports.entry(id.to_string()).or_default();
                for a in node.attributes() {
                    if !SPECIAL_ATTRIBUTES.contains(&a.name()) && !a.name().starts_with('_') {
                        ports.insert(a.name().to_string());
                    }
                }
            }
        }
    }

    /// Writes one node at `indent` as a list item (`- Kind: ...`) or as a value.
    fn node(&mut self, node: Node, indent: usize, item: bool, out: &mut String) {
        let pad = " ".repeat(indent);
        let lead = if item {
            format!("{pad}- ")
        } else {
            pad.clone()
        };
        let inner = if item { indent + 2 } else { indent };
        let tag = node.tag_name().name();
        // v3 generic wrappers: <Action ID="X"/>, <Condition ID="X"/>, ...
        let kind = match tag {
            "Action" | "Condition" | "Control" | "Decorator" => node.attribute("ID").unwrap_or(tag),
            other => other,
        };
        let children: Vec<Node> = node.children().filter(|n| n.is_element()).collect();
        let mut attrs: Vec<(String, String)> = node
            .attributes()
            .filter(|a| {
                a.name() != "ID" || !matches!(tag, "Action" | "Condition" | "Control" | "Decorator")
            })
            .map(|a| {
                let renamed = RENAMED_ATTRIBUTES
                    .iter()
                    .find(|(k, from, _)| *k == kind && *from == a.name())
                    .map(|(_, _, to)| *to);
                (
                    renamed.unwrap_or(a.name()).to_string(),
                    a.value().to_string(),
                )
            })
            .collect();
        if UNSUPPORTED.contains(&kind) {
            self.issue(
                node,
                format!("<{kind}> has no jamb equivalent; replaced by AlwaysFailure"),
            );
            let _ = writeln!(out, "{lead}AlwaysFailure");
            return;
        }
        if kind == "SubTree" {
            let id = attrs
                .iter()
                .find(|(k, _)| k == "ID")
                .map(|(_, v)| v.clone())
                .unwrap_or_default();
            attrs.retain(|(k, _)| k != "ID");
            let _ = writeln!(out, "{lead}{}: {}", scalar(&id), flow_map(&attrs));
            return;
        }
        if let Some((_, jamb)) = CONTROLS.iter().find(|(x, _)| *x == kind) {
            if attrs.is_empty() {
                let _ = writeln!(out, "{lead}{jamb}:");
            } else {
                let _ = writeln!(out, "{lead}{jamb}:");
                for (k, v) in &attrs {
                    let _ = writeln!(out, "{}  {}: {}", " ".repeat(inner), scalar(k), value(v));
                }
                let _ = writeln!(out, "{}  children:", " ".repeat(inner));
            }
            if children.is_empty() {
                self.issue(node, format!("<{kind}> has no children"));
            }
            let child_indent = if attrs.is_empty() {
                inner + 2
            } else {
                inner + 4
            };
            for child in children {
                self.node(child, child_indent, true, out);
            }
            return;
        }
        if let Some((_, jamb)) = DECORATORS.iter().find(|(x, _)| *x == kind) {
            let _ = writeln!(out, "{lead}{jamb}:");
            for (k, v) in &attrs {
                let _ = writeln!(out, "{}  {}: {}", " ".repeat(inner), scalar(k), value(v));
            }
            let _ = writeln!(out, "{}  child:", " ".repeat(inner));
            match children.as_slice() {
                [only] => self.node(*only, inner + 4, false, out),
                _ => {
                    self.issue(
                        node,
                        format!(
                            "<{kind}> must have exactly one child, has {}",
                            children.len()
                        ),
                    );
                    let _ = writeln!(out, "{}    AlwaysFailure", " ".repeat(inner));
                }
            }
            return;
        }
        if !children.is_empty() {
            self.issue(
                node,
                format!(
                    "<{kind}> is not a built-in control or decorator; its children are dropped"
                ),
            );
        }
        if attrs.is_empty() {
            let _ = writeln!(out, "{lead}{}", scalar(kind));
        } else {
            let _ = writeln!(out, "{lead}{}: {}", scalar(kind), flow_map(&attrs));
        }
    }
}

fn flow_map(attrs: &[(String, String)]) -> String {
    if attrs.is_empty() {
        return "{}".into();
    }
    let parts: Vec<String> = attrs
        .iter()
        .map(|(k, v)| format!("{}: {}", scalar(k), value(v)))
        .collect();
    format!("{{ {} }}", parts.join(", "))
}

/// An attribute value: numbers and booleans stay plain, everything else is quoted.
fn value(text: &str) -> String {
    let plain = !text.is_empty()
        && (text.parse::<f64>().is_ok_and(|f| f.is_finite()) || matches!(text, "true" | "false"))
        && !text.starts_with(['+', '.']);
    if plain {
        text.to_string()
    } else {
        quoted(text)
    }
}

/// A key or name: plain when it is a simple identifier.
fn scalar(text: &str) -> String {
    if !text.is_empty()
        && text.chars().all(|c| c.is_alphanumeric() || c == '_')
        && !text.starts_with(|c: char| c.is_ascii_digit())
        && !matches!(text, "true" | "false" | "null" | "yes" | "no")
    {
        text.to_string()
    } else {
        quoted(text)
    }
}

fn quoted(text: &str) -> String {
    let mut s = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            '\n' => s.push_str("\\n"),
            '\t' => s.push_str("\\t"),
            c => s.push(c),
        }
    }
    s.push('"');
    s
}

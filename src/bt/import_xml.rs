//! Conversion of BehaviorTree.CPP v4 XML trees into jamb's YAML.
//!
//! Trees (`<BehaviorTree ID>`), the main tree (`main_tree_to_execute`),
//! built-in nodes (with the v3 spellings BehaviorTree.CPP still accepts),
//! `<SubTree ID>` with port remapping and `_autoremap`, pre/post conditions,
//! scripts, and custom leaves (`<Name/>` or `<Action ID="Name"/>`) are
//! converted. Subtree ports come from `<TreeNodesModel>` when present and
//! otherwise from the remappings written at the call sites; a model's port
//! types, defaults, directions and descriptions, and its metadata
//! description, become the tree's declarations. Attribute values are typed
//! as [`super::btcpp`] says (`json:` values become YAML values), and XML
//! comments become YAML comments, so jamb's own export comes back whole.
//! Anything that cannot be converted is reported with its XML line; the
//! rest is kept.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use roxmltree::{Document, Node};

use super::btcpp::{
    bool_from_text, reads_as_scalar, text_value, type_from_btcpp, types_by_text, JSON_PREFIX,
};
use super::ports::{PortType, Value};
use super::registry::Registry;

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

const CONTROLS: [(&str, &str); 18] = [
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
    ("Switch2", "Switch2"),
    ("Switch3", "Switch3"),
    ("Switch4", "Switch4"),
    ("Switch5", "Switch5"),
    ("Switch6", "Switch6"),
    ("TryCatch", "TryCatch"),
    ("AsyncSequence", "AsyncSequence"),
    ("AsyncFallback", "AsyncFallback"),
];

const DECORATORS: [(&str, &str); 18] = [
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
    ("Precondition", "Precondition"),
    ("LoopInt", "LoopInt"),
    ("LoopDouble", "LoopDouble"),
    ("LoopString", "LoopString"),
    ("LoopBool", "LoopBool"),
    ("SkipUnlessUpdated", "SkipUnlessUpdated"),
    ("WaitValueUpdate", "WaitValueUpdate"),
    ("SubTreePlus", "SubTree"),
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
    subtree_ports: BTreeMap<String, Vec<ModelPort>>,
    /// Tree descriptions from the model's metadata.
    descriptions: BTreeMap<String, String>,
    /// The built-in kinds, for the types of their ports.
    builtins: Registry,
    /// `(kind, port)` of custom nodes whose model types the port `bool`.
    model_bools: BTreeSet<(String, String)>,
}

/// A subtree port as the model declares it (only a name when it comes
/// from a call site).
#[derive(Debug, Clone, Default)]
struct ModelPort {
    name: String,
    direction: Option<&'static str>,
    ty: Option<String>,
    default: Option<String>,
    description: Option<String>,
    /// The model element, for reporting a bad default.
    line: u32,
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
        descriptions: BTreeMap::new(),
        builtins: Registry::with_builtins(),
        model_bools: BTreeSet::new(),
    };
    c.collect_subtree_ports(root);
    c.collect_model_bools(root);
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
        comments_before(*tree, 2, &mut out);
        let _ = writeln!(out, "  {}:", scalar(id));
        if let Some(text) = c.descriptions.get(id) {
            let _ = writeln!(out, "    description: {}", quoted(text));
        }
        let ports = c.subtree_ports.get(id).cloned().unwrap_or_default();
        if !ports.is_empty() {
            out.push_str("    ports:\n");
            for p in &ports {
                let spec = c.port_spec(p);
                let _ = writeln!(out, "      {}: {spec}", scalar(&p.name));
            }
        }
        let children: Vec<Node> = tree.children().filter(|n| n.is_element()).collect();
        match children.as_slice() {
            [only] => {
                out.push_str("    root:\n");
                c.node(*only, 6, false, &mut out);
                comments_after(*tree, 4, &mut out);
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
    comments_after(root, 0, &mut out);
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

const SPECIAL_ATTRIBUTES: [&str; 3] = ["ID", "name", "_autoremap"];

impl Converter<'_> {
    fn issue(&mut self, node: Node, message: String) {
        let line = self.doc.text_pos_at(node.range().start).row;
        self.issues.push(ImportIssue { line, message });
    }

    /// A tree port's YAML: `null` when only its name is known, else
    /// `{type, default, description, direction}`.
    fn port_spec(&mut self, p: &ModelPort) -> String {
        let mut fields = Vec::new();
        let ty = p.ty.as_deref().map(type_from_btcpp);
        if let Some(ty) = &ty {
            fields.push(format!("type: {}", quoted(ty.name())));
        }
        // A `{key}` default is a remapping, written at the calls instead (see `node`).
        if let Some(d) = p.default.as_ref().filter(|d| !is_entry(d)) {
            let text = match &ty {
                Some(PortType::Bool) if bool_from_text(d).is_some() => {
                    bool_from_text(d).unwrap_or_default().to_string()
                }
                // A number or bool as it is; anything else (`{key}`, empty, text) quoted, so
                // the YAML stays well formed and the loader checks the value.
                Some(t) if types_by_text(t) && *t != PortType::String && reads_as_scalar(d) => {
                    d.clone()
                }
                Some(t) if types_by_text(t) && *t != PortType::String => quoted(d),
                Some(PortType::String) => quoted(d),
                _ => match yaml_value(d) {
                    Ok(v) => v,
                    Err(e) => {
                        self.issues.push(ImportIssue {
                            line: p.line,
                            message: format!("default of port '{}': {e}; kept as text", p.name),
                        });
                        quoted(d)
                    }
                },
            };
            fields.push(format!("default: {text}"));
        }
        if let Some(d) = &p.description {
            fields.push(format!("description: {}", quoted(d)));
        }
        if let Some(d) = p.direction {
            fields.push(format!("direction: {d}"));
        }
        if fields.is_empty() {
            "null".into()
        } else {
            format!("{{ {} }}", fields.join(", "))
        }
    }

    /// An attribute's YAML value; a `json:` value that is not JSON is
    /// reported and kept as text.
    fn value(&mut self, node: Node, text: &str) -> String {
        match yaml_value(text) {
            Ok(v) => v,
            Err(e) => {
                self.issue(node, format!("{e}; kept as text"));
                quoted(text)
            }
        }
    }

    fn flow_map(&mut self, node: Node, kind: &str, attrs: &[(String, String)]) -> String {
        if attrs.is_empty() {
            return "{}".into();
        }
        let parts: Vec<String> = attrs
            .iter()
            .map(|(k, v)| format!("{}: {}", scalar(k), self.attribute(node, kind, k, v)))
            .collect();
        format!("{{ {} }}", parts.join(", "))
    }

    /// True when `kind`'s port `name` is a boolean: `_autoremap`, a
    /// built-in's `bool` port, or one a model types `bool`.
    fn is_bool(&self, kind: &str, name: &str) -> bool {
        if name == "_autoremap" {
            return true;
        }
        let typed_bool =
            |ty: &Option<String>| ty.as_deref().map(type_from_btcpp) == Some(PortType::Bool);
        if let Some(ports) = self.subtree_ports.get(kind) {
            return ports.iter().any(|p| p.name == name && typed_bool(&p.ty));
        }
        if let Some(spec) = self.builtins.spec(kind) {
            return spec.find_port(name).is_some_and(|p| p.ty == PortType::Bool);
        }
        self.model_bools
            .contains(&(kind.to_string(), name.to_string()))
    }

    /// An attribute's YAML value: a boolean port's text read as
    /// BehaviorTree.CPP reads it (`1`, `0`, `true`, `False`, ...), anything
    /// else as [`Converter::value`] says. Text BehaviorTree.CPP would refuse
    /// as a boolean is reported and kept as text.
    fn attribute(&mut self, node: Node, kind: &str, name: &str, text: &str) -> String {
        if !self.is_bool(kind, name) || is_entry(text) {
            return self.value(node, text);
        }
        match bool_from_text(text) {
            Some(b) => b.to_string(),
            None => {
                self.issue(
                    node,
                    format!(
                        "{name}=\"{text}\" is not a boolean as BehaviorTree.CPP reads one \
                         (1, 0, true, false, True, False, TRUE, FALSE); kept as text"
                    ),
                );
                quoted(text)
            }
        }
    }

    /// The `bool` ports the models of custom (non-subtree) nodes declare.
    fn collect_model_bools(&mut self, root: Node) {
        for model in root.children().filter(|n| n.has_tag_name("TreeNodesModel")) {
            for decl in model.children().filter(|n| n.is_element()) {
                let Some(id) = decl.attribute("ID") else {
                    continue;
                };
                if decl.has_tag_name("SubTree") {
                    continue;
                }
                for p in decl.children().filter(|n| n.is_element()) {
                    let is_port = matches!(
                        p.tag_name().name(),
                        "input_port" | "output_port" | "inout_port"
                    );
                    let typed_bool =
                        p.attribute("type").map(type_from_btcpp) == Some(PortType::Bool);
                    if let (true, true, Some(name)) = (is_port, typed_bool, p.attribute("name")) {
                        self.model_bools.insert((id.to_string(), name.to_string()));
                    }
                }
            }
        }
    }

    fn collect_subtree_ports(&mut self, root: Node) {
        for model in root.children().filter(|n| n.has_tag_name("TreeNodesModel")) {
            for decl in model.children().filter(|n| n.has_tag_name("SubTree")) {
                if let Some(id) = decl.attribute("ID") {
                    let mut found = Vec::new();
                    for p in decl.children().filter(|n| n.is_element()) {
                        let direction = match p.tag_name().name() {
                            "input_port" => None,
                            "output_port" => Some("output"),
                            "inout_port" => Some("inout"),
                            "MetadataFields" => {
                                let text = p
                                    .children()
                                    .filter_map(|m| m.attribute("description"))
                                    .next();
                                if let Some(text) = text {
                                    self.descriptions.insert(id.to_string(), text.to_string());
                                }
                                continue;
                            }
                            _ => continue,
                        };
                        let Some(name) = p.attribute("name") else {
                            continue;
                        };
                        // BehaviorTree.CPP reads a subtree port's description as an
                        // attribute and writes a node port's as text: take either.
                        let text = p.text().map(str::trim).filter(|t| !t.is_empty());
                        found.push(ModelPort {
                            name: name.to_string(),
                            direction,
                            ty: p.attribute("type").map(str::to_string),
                            default: p.attribute("default").map(str::to_string),
                            description: p.attribute("description").or(text).map(str::to_string),
                            line: self.doc.text_pos_at(p.range().start).row,
                        });
                    }
                    let ports = self.subtree_ports.entry(id.to_string()).or_default();
                    for p in found {
                        if ports.iter().all(|q| q.name != p.name) {
                            ports.push(p);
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
                    let named = ports.iter().any(|p| p.name == a.name());
                    if !SPECIAL_ATTRIBUTES.contains(&a.name())
                        && !a.name().starts_with('_')
                        && !named
                    {
                        ports.push(ModelPort {
                            name: a.name().to_string(),
                            ..ModelPort::default()
                        });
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
        comments_before(node, indent, out);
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
        if matches!(kind, "SubTree" | "SubTreePlus") {
            let id = attrs
                .iter()
                .find(|(k, _)| k == "ID")
                .map(|(_, v)| v.clone())
                .unwrap_or_default();
            attrs.retain(|(k, _)| k != "ID");
            // v3's SubTreePlus spelled the flag with two underscores.
            for (k, _) in attrs.iter_mut() {
                if kind == "SubTreePlus" && k == "__autoremap" {
                    *k = "_autoremap".into();
                }
            }
            // BehaviorTree.CPP remaps a port the call leaves out to its model's
            // `{key}` default, unless the call remaps automatically.
            let auto = attrs
                .iter()
                .any(|(k, v)| k == "_autoremap" && bool_from_text(v) == Some(true));
            if !auto {
                let defaults: Vec<(String, String)> = self
                    .subtree_ports
                    .get(&id)
                    .into_iter()
                    .flatten()
                    .filter_map(|p| Some((p.name.clone(), p.default.clone()?)))
                    .filter(|(name, d)| is_entry(d) && attrs.iter().all(|(k, _)| k != name))
                    .collect();
                attrs.extend(defaults);
            }
            let map = self.flow_map(node, &id, &attrs);
            let _ = writeln!(out, "{lead}{}: {map}", scalar(&id));
            return;
        }
        if let Some((_, jamb)) = CONTROLS.iter().find(|(x, _)| *x == kind) {
            if attrs.is_empty() {
                let _ = writeln!(out, "{lead}{jamb}:");
            } else {
                let _ = writeln!(out, "{lead}{jamb}:");
                for (k, v) in &attrs {
                    let v = self.attribute(node, jamb, k, v);
                    let _ = writeln!(out, "{}  {}: {v}", " ".repeat(inner), scalar(k));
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
            comments_after(node, child_indent, out);
            return;
        }
        if let Some((_, jamb)) = DECORATORS.iter().find(|(x, _)| *x == kind) {
            let _ = writeln!(out, "{lead}{jamb}:");
            for (k, v) in &attrs {
                let v = self.attribute(node, jamb, k, v);
                let _ = writeln!(out, "{}  {}: {v}", " ".repeat(inner), scalar(k));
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
            let map = self.flow_map(node, kind, &attrs);
            let _ = writeln!(out, "{lead}{}: {map}", scalar(kind));
        }
    }
}

/// True for a blackboard reference, `{key}`.
fn is_entry(text: &str) -> bool {
    text.len() > 2 && text.starts_with('{') && text.ends_with('}')
}

/// An attribute's text as YAML: `json:` values as YAML values, numbers and
/// booleans plain, everything else quoted text.
fn yaml_value(text: &str) -> Result<String, String> {
    if text.starts_with(JSON_PREFIX) {
        return text_value(text).map(|v| yaml_flow(&v));
    }
    Ok(if reads_as_scalar(text) {
        text.to_string()
    } else {
        quoted(text)
    })
}

/// A value in YAML flow style (strings always quoted).
fn yaml_flow(value: &Value) -> String {
    match value {
        Value::Null => "null".into(),
        Value::Bool(_) | Value::Number(_) => value.to_string(),
        Value::String(s) => quoted(s),
        Value::Array(items) => {
            let parts: Vec<String> = items.iter().map(yaml_flow).collect();
            format!("[{}]", parts.join(", "))
        }
        Value::Object(map) => {
            let parts: Vec<String> = map
                .iter()
                .map(|(k, v)| format!("{}: {}", quoted(k), yaml_flow(v)))
                .collect();
            format!("{{{}}}", parts.join(", "))
        }
    }
}

/// The XML comments right before `node` (after the previous element), as
/// YAML comment lines at `indent`.
fn comments_before(node: Node, indent: usize, out: &mut String) {
    comments_back_to_element(node.prev_siblings().skip(1), indent, out);
}

/// The XML comments after the last element child of `node`.
fn comments_after(node: Node, indent: usize, out: &mut String) {
    comments_back_to_element(node.children().rev(), indent, out);
}

/// The comments among `backwards` (nodes walked back from a point) up to the first
/// element, written in document order.
fn comments_back_to_element<'a, 'i: 'a>(
    backwards: impl Iterator<Item = Node<'a, 'i>>,
    indent: usize,
    out: &mut String,
) {
    let mut texts: Vec<&str> = backwards
        .take_while(|n| !n.is_element())
        .filter(|n| n.is_comment())
        .filter_map(|n| n.text())
        .collect();
    texts.reverse();
    write_comments(&texts, indent, out);
}

/// `<!-- text -->` becomes `# text`: the space the export adds before
/// `-->` is taken off again.
fn write_comments(texts: &[&str], indent: usize, out: &mut String) {
    for text in texts {
        let text = text.strip_suffix(' ').unwrap_or(text);
        for line in text.lines() {
            let _ = writeln!(out, "{}#{}", " ".repeat(indent), line);
        }
        if text.is_empty() {
            let _ = writeln!(out, "{}#", " ".repeat(indent));
        }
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
            '\r' => s.push_str("\\r"),
            c if c.is_control() => {
                let _ = write!(s, "\\u{:04X}", c as u32);
            }
            c => s.push(c),
        }
    }
    s.push('"');
    s
}

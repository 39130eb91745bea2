//! Conversion of loaded jamb trees into BehaviorTree.CPP v4 XML, so Groot2
//! can open, show and edit them and `import-xml` gives them back.
//!
//! Every tree of the set (the file and what it includes) becomes a
//! `<BehaviorTree ID>`; nodes keep their kinds (the built-ins have
//! BehaviorTree.CPP's names), instance names, ports as written, pre/post
//! conditions and `_autoremap`. A `<TreeNodesModel>` declares every custom
//! leaf used (from its manifest) and every tree's ports, types, defaults and
//! descriptions. Comments become XML comments.
//!
//! What YAML says and this XML cannot, or what only jamb understands, is
//! reported with its YAML location ([`ExportIssue`]); nothing is dropped
//! without an issue.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::fmt;

use super::btcpp::{
    queue_text, types_by_text, value_text, JAMB_ONLY_BUILTINS, JSON_PREFIX, QUEUE_LOOPS,
    SHARED_BUILTINS,
};
use super::conditions::ConditionKind;
use super::loader::{split_location, Arg, ResolvedNode, ResolvedTree, TreeSet};
use super::ports::{entry_reference, PortDirection, PortSpec, PortType};
use super::registry::{Category, NodeSpec};
use super::xml_writer::{comment_text, forbidden_char, is_xml_name, render, Element, XmlNode};
use super::yaml::{parse_documents, source_notes, YamlKind};

/// How much of something the XML keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IssueKind {
    /// Not in the XML (or changed there): `import-xml` cannot restore it.
    NotKept,
    /// In the XML in a form BehaviorTree.CPP and Groot2 tolerate and
    /// `import-xml` restores, but that only jamb understands or runs.
    JambOnly,
}

/// One thing the XML does not say the way the YAML did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExportIssue {
    /// `file:line:column` in the YAML.
    pub location: String,
    pub kind: IssueKind,
    pub message: String,
}

impl fmt::Display for ExportIssue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self.kind {
            IssueKind::NotKept => "not kept",
            IssueKind::JambOnly => "jamb only",
        };
        write!(f, "{}: {kind}: {}", self.location, self.message)
    }
}

/// The XML document and what it does not keep.
#[derive(Debug, Clone)]
pub struct Exported {
    pub xml: String,
    pub issues: Vec<ExportIssue>,
}

/// Element names the XML format gives a meaning of its own: a leaf kind of
/// that name is written `<Action ID="...">`.
const RESERVED_TAGS: [&str; 9] = [
    "Action",
    "Condition",
    "Control",
    "Decorator",
    "SubTree",
    "BehaviorTree",
    "TreeNodesModel",
    "include",
    "root",
];

/// Exports a loaded tree set. `source` gives the text of a file by the
/// label the loader used (its path); comments and includes are read from
/// it, and a file without text is reported as such.
pub fn export_xml(set: &TreeSet, source: &dyn Fn(&str) -> Option<String>) -> Exported {
    let mut x = Exporter {
        set,
        issues: Vec::new(),
        leaves: BTreeMap::new(),
        noted_kinds: BTreeSet::new(),
        comments: BTreeMap::new(),
    };
    for file in &set.files {
        x.read_source(file, source);
    }
    let mut root = Element::new("root")
        .attr("BTCPP_format", "4")
        .attr("main_tree_to_execute", &set.main);
    let mut trees: Vec<&ResolvedTree> = set.trees.values().collect();
    let file_index = |f: &str| set.files.iter().position(|x| x == f).unwrap_or(usize::MAX);
    trees.sort_by_key(|t| (file_index(&t.file), split_location(&t.location).1));
    for (i, tree) in trees.iter().enumerate() {
        let last_of_file = trees.get(i + 1).is_none_or(|next| next.file != tree.file);
        let (before, element) = x.tree(tree, last_of_file);
        root.children.extend(before);
        root.push(element);
    }
    for file in &set.files {
        let rest: Vec<XmlNode> = x.take_comments(file, usize::MAX);
        root.children.extend(rest);
    }
    root.push(x.models(&trees));
    Exported {
        xml: render(&root),
        issues: x.issues,
    }
}

struct Exporter<'a> {
    set: &'a TreeSet,
    issues: Vec<ExportIssue>,
    /// Leaf kinds that need a model, with the port names the trees give them.
    leaves: BTreeMap<String, BTreeSet<String>>,
    /// Kinds already reported, so a kind used often is reported once.
    noted_kinds: BTreeSet<String>,
    /// Comments not yet placed, by file, in line order.
    comments: BTreeMap<String, VecDeque<(usize, String)>>,
}

impl Exporter<'_> {
    fn issue(&mut self, location: String, kind: IssueKind, message: String) {
        self.issues.push(ExportIssue {
            location,
            kind,
            message,
        });
    }

    /// Comments, aliases and includes of one file, from its text.
    fn read_source(&mut self, file: &str, source: &dyn Fn(&str) -> Option<String>) {
        let Some(text) = source(file) else {
            self.issue(
                format!("{file}:1:1"),
                IssueKind::NotKept,
                "the file's text is not available: its comments are not exported".into(),
            );
            return;
        };
        let notes = source_notes(&text);
        if let Some(first) = notes.comments.first() {
            self.issue(
                format!("{file}:{}", first.mark),
                IssueKind::JambOnly,
                format!(
                    "{} comment line(s) are written as XML comments before the node that follows \
                     them: import-xml restores them, Groot2 does not keep them when it saves",
                    notes.comments.len()
                ),
            );
        }
        let mut queue = VecDeque::new();
        for c in notes.comments {
            let (text, changed) = comment_text(&format!("{} ", c.text));
            if changed {
                self.issue(
                    format!("{file}:{}", c.mark),
                    IssueKind::NotKept,
                    "an XML comment cannot hold `--` or end with `-`: written with `- -`".into(),
                );
            }
            queue.push_back((c.mark.line, text));
        }
        self.comments.insert(file.to_string(), queue);
        for mark in notes.aliases {
            self.issue(
                format!("{file}:{mark}"),
                IssueKind::NotKept,
                "a YAML alias: the XML has a copy of the anchored node (import-xml gives the copy)"
                    .into(),
            );
        }
        if let Some(doc) = parse_documents(&text)
            .ok()
            .and_then(|d| d.into_iter().next())
        {
            if let Some((key, value)) = doc
                .as_map()
                .and_then(|m| m.iter().find(|(k, _)| k.as_str() == Some("include")))
            {
                let files: Vec<&str> = match &value.kind {
                    YamlKind::Seq(items) => items.iter().filter_map(|i| i.as_str()).collect(),
                    _ => value.as_str().into_iter().collect(),
                };
                self.issue(
                    format!("{file}:{}", key.mark),
                    IssueKind::NotKept,
                    format!(
                        "`include: [{}]`: the included trees are written into this document, \
                         so import-xml gives one file with all of them",
                        files.join(", ")
                    ),
                );
            }
        }
    }

    /// The comments of `file` up to and including `line`, as XML comments.
    fn take_comments(&mut self, file: &str, line: usize) -> Vec<XmlNode> {
        let mut out = Vec::new();
        if let Some(queue) = self.comments.get_mut(file) {
            while queue.front().is_some_and(|(l, _)| *l <= line) {
                if let Some((_, text)) = queue.pop_front() {
                    out.push(XmlNode::Comment(text));
                }
            }
        }
        out
    }

    /// The comments before the tree, and its `<BehaviorTree>`.
    fn tree(&mut self, tree: &ResolvedTree, last_of_file: bool) -> (Vec<XmlNode>, Element) {
        let (file, mark) = split_location(&tree.location);
        let before = self.take_comments(&file, mark.line);
        let mut element = Element::new("BehaviorTree").attr("ID", &tree.name);
        self.check_text(&tree.location, "tree name", &tree.name);
        let (leading, root) = self.node(&tree.root);
        element.children.extend(leading);
        element.push(root);
        if last_of_file {
            element
                .children
                .extend(self.take_comments(&file, usize::MAX));
        }
        (before, element)
    }

    fn node(&mut self, n: &ResolvedNode) -> (Vec<XmlNode>, Element) {
        let (file, mark) = split_location(&n.location);
        let leading = self.take_comments(&file, mark.line);
        let mut e = match &n.subtree {
            Some((id, auto_remap)) => self.subtree(n, id, *auto_remap),
            None => self.kind_node(n),
        };
        for child in &n.children {
            let (comments, c) = self.node(child);
            e.children.extend(comments);
            e.push(c);
        }
        (leading, e)
    }

    fn subtree(&mut self, n: &ResolvedNode, id: &str, auto_remap: bool) -> Element {
        let mut e = Element::new("SubTree").attr("ID", id);
        if let Some(name) = &n.name {
            self.check_text(&n.location, "name", name);
            e.set("name", name);
        }
        let target = self.set.trees.get(id);
        for arg in &n.written {
            let port = target.and_then(|t| t.ports.iter().find(|p| p.name == arg.name));
            match arg.name.as_str() {
                "id" if port.is_none() => {}
                "_autoremap" => e.set("_autoremap", if auto_remap { "true" } else { "false" }),
                _ if ConditionKind::from_key(&arg.name).is_some() => self.condition(&mut e, n, arg),
                _ => {
                    let ty = port.map(|p| p.ty.clone()).unwrap_or_default();
                    self.port(&mut e, n, arg, &ty);
                }
            }
        }
        // BehaviorTree.CPP refuses a SubTree that leaves a model port without
        // a default unmapped; jamb leaves that entry unset.
        if let Some(target) = target.filter(|_| !auto_remap) {
            for p in &target.ports {
                if p.default.is_none() && n.written.iter().all(|a| a.name != p.name) {
                    self.issue(
                        n.location.clone(),
                        IssueKind::JambOnly,
                        format!(
                            "port '{}' of tree '{id}' has no default and is not given here: \
                             jamb leaves the entry unset, BehaviorTree.CPP refuses to load a \
                             SubTree that does not remap it",
                            p.name
                        ),
                    );
                }
            }
        }
        e
    }

    fn kind_node(&mut self, n: &ResolvedNode) -> Element {
        let spec = self.set.registry().spec(&n.kind);
        let is_leaf = matches!(n.category, Category::Leaf);
        let mut e = if is_xml_name(&n.kind) && !RESERVED_TAGS.contains(&n.kind.as_str()) {
            Element::new(&n.kind)
        } else {
            let generic = match n.category {
                Category::Control { .. } => "Control",
                Category::Decorator => "Decorator",
                _ if spec.is_some_and(|s| s.condition) => "Condition",
                _ => "Action",
            };
            self.check_text(&n.location, "kind", &n.kind);
            Element::new(generic).attr("ID", &n.kind)
        };
        if let Some(name) = &n.name {
            self.check_text(&n.location, "name", name);
            e.set("name", name);
        }
        if is_leaf && !SHARED_BUILTINS.contains(&n.kind.as_str()) {
            let ports = self.leaves.entry(n.kind.clone()).or_default();
            ports.extend(n.written.iter().map(|a| a.name.clone()));
        }
        if let Some((kind, why)) = JAMB_ONLY_BUILTINS.iter().find(|(k, _)| *k == n.kind) {
            if self.noted_kinds.insert(kind.to_string()) {
                self.issue(n.location.clone(), IssueKind::JambOnly, why.to_string());
            }
        }
        for arg in &n.written {
            if ConditionKind::from_key(&arg.name).is_some() {
                self.condition(&mut e, n, arg);
            } else {
                let ty = spec
                    .and_then(|s| s.find_port(&arg.name))
                    .map(|p| p.ty.clone())
                    .unwrap_or_default();
                self.port(&mut e, n, arg, &ty);
            }
        }
        e
    }

    fn condition(&mut self, e: &mut Element, n: &ResolvedNode, arg: &Arg) {
        let code = arg.value.as_str().unwrap_or_default();
        let at = format!("{}:{}", file_of(&n.location), arg.value.mark);
        self.check_text(&at, &arg.name, code);
        self.check_script(&at, &arg.name, code);
        e.set(&arg.name, code);
    }

    /// Reports what a script uses that only jamb's engine provides.
    fn check_script(&mut self, at: &str, what: &str, code: &str) {
        if mentions(code, crate::bt::node::LAST_FAILURE_ENTRY) {
            self.issue(
                at.to_string(),
                IssueKind::JambOnly,
                format!(
                    "{what} uses `last_failure`, the reason code jamb leaves when a node fails; \
                     BehaviorTree.CPP sets no such entry (nor the reason codes as enums)"
                ),
            );
        }
    }

    /// One port as an attribute: entry references and text of text-typed
    /// ports as written, other values in BehaviorTree.CPP's notation.
    fn port(&mut self, e: &mut Element, n: &ResolvedNode, arg: &Arg, ty: &PortType) {
        let at = format!("{}:{}", file_of(&n.location), arg.mark);
        if !is_xml_name(&arg.name) {
            self.issue(
                at,
                IssueKind::NotKept,
                format!(
                    "port '{}' is not an XML attribute name: it is left out",
                    arg.name
                ),
            );
            return;
        }
        if !btcpp_port_name(&arg.name) {
            self.issue(
                at.clone(),
                IssueKind::JambOnly,
                format!(
                    "BehaviorTree.CPP takes '{}' for an attribute, not a port (port names start \
                     with a letter and have no '.')",
                    arg.name
                ),
            );
        }
        let scalar = match &arg.value.kind {
            YamlKind::Scalar { text, .. } => Some(text.as_str()),
            _ => None,
        };
        let list_queue = QUEUE_LOOPS.contains(&n.kind.as_str())
            && arg.name == "queue"
            && matches!(arg.value.kind, YamlKind::Seq(_));
        let text = match scalar {
            Some(t) if entry_reference(t, &arg.name).is_some() || types_by_text(ty) => {
                t.to_string()
            }
            _ if list_queue => match queue_text(&arg.value.to_value()) {
                Some(text) => text,
                None => {
                    let (text, _) = value_text(&arg.value.to_value(), ty);
                    self.issue(
                        at.clone(),
                        IssueKind::JambOnly,
                        format!(
                            "this queue cannot be written as BehaviorTree.CPP's 'a;b;c' text (an \
                             element is empty, structured or holds ';'): written as {text}, \
                             which BehaviorTree.CPP's {} does not read",
                            n.kind
                        ),
                    );
                    text
                }
            },
            _ => {
                let (text, text_as_json) = value_text(&arg.value.to_value(), ty);
                if text_as_json {
                    self.issue(
                        at.clone(),
                        IssueKind::JambOnly,
                        format!(
                            "the text {text} is written in json: form so that it stays text on \
                             port '{}' ({ty}); BehaviorTree.CPP reads it as the literal text",
                            arg.name
                        ),
                    );
                }
                text
            }
        };
        if *ty == PortType::Named("script".into()) {
            self.check_script(&at, &arg.name, &text);
        }
        if text.starts_with(JSON_PREFIX) && types_by_text(ty) {
            self.issue(
                at.clone(),
                IssueKind::NotKept,
                format!(
                    "the text of port '{}' starts with json:, so import-xml reads it as JSON",
                    arg.name
                ),
            );
        }
        self.check_text(&at, &arg.name, &text);
        e.set(&arg.name, &text);
    }

    /// Reports characters XML cannot hold (the writer replaces them).
    fn check_text(&mut self, at: &str, what: &str, text: &str) {
        if let Some(c) = forbidden_char(text) {
            self.issue(
                at.to_string(),
                IssueKind::NotKept,
                format!(
                    "{what}: the character U+{:04X} cannot be written in XML; written as U+FFFD",
                    c as u32
                ),
            );
        }
    }

    fn models(&mut self, trees: &[&ResolvedTree]) -> Element {
        let mut model = Element::new("TreeNodesModel");
        let leaves = std::mem::take(&mut self.leaves);
        for (kind, used) in &leaves {
            let Some(spec) = self.set.registry().spec(kind) else {
                continue;
            };
            model.push(self.leaf_model(spec, used));
        }
        for tree in trees {
            if tree.ports.is_empty() && tree.description.is_empty() {
                continue;
            }
            let mut e = Element::new("SubTree").attr("ID", &tree.name);
            for p in &tree.ports {
                let mut port = port_element(p.direction, &p.name, &p.ty, p.default.as_ref());
                if !p.description.is_empty() {
                    port.set("description", &p.description);
                }
                if !is_xml_name(&p.name) {
                    self.issue(
                        format!("{}:{}", tree.file, p.mark),
                        IssueKind::NotKept,
                        format!("port '{}' is not an XML name: Groot2 cannot use it", p.name),
                    );
                }
                e.push(port);
            }
            if !tree.description.is_empty() {
                e.push(metadata(&tree.description));
            }
            model.push(e);
        }
        model
    }

    fn leaf_model(&mut self, spec: &NodeSpec, used: &BTreeSet<String>) -> Element {
        let tag = if spec.condition {
            "Condition"
        } else {
            "Action"
        };
        let mut e = Element::new(tag).attr("ID", &spec.kind);
        for p in &spec.ports {
            e.push(leaf_port(p));
        }
        if spec.open_ports {
            for name in used
                .iter()
                .filter(|n| spec.find_port(n).is_none() && ConditionKind::from_key(n).is_none())
            {
                e.push(Element::new("input_port").attr("name", name));
            }
        }
        if !spec.description.is_empty() {
            e.push(metadata(&spec.description));
        }
        e
    }
}

/// Exports a set and imports the XML again, loaded against the same
/// registry: the tree `import-xml` gives back (for checks that it is the
/// same tree).
pub fn round_trip(set: &TreeSet) -> Result<TreeSet, String> {
    let exported = export_xml(set, &|_| None);
    let imported = super::import_xml::import_xml(&exported.xml)
        .map_err(|e| format!("the export does not import: line {}: {}", e.line, e.message))?;
    if let Some(issue) = imported.issues.first() {
        return Err(format!(
            "the export imports with issues: line {}: {}",
            issue.line, issue.message
        ));
    }
    let label = format!(
        "{} (XML round trip)",
        set.files.first().map_or("", String::as_str)
    );
    TreeSet::load_str(&imported.yaml, &label, set.registry(), Some(&set.main))
        .map_err(|e| format!("the imported tree does not load: {e}\n{}", imported.yaml))
}

/// A leaf's port in its model: description as text, as BehaviorTree.CPP writes it.
fn leaf_port(p: &PortSpec) -> Element {
    let mut e = port_element(p.direction, &p.name, &p.ty, p.default.as_ref());
    if !p.description.is_empty() {
        e.children.push(XmlNode::Text(p.description.clone()));
    }
    e
}

fn port_element(
    direction: PortDirection,
    name: &str,
    ty: &PortType,
    default: Option<&serde_json::Value>,
) -> Element {
    let tag = match direction {
        PortDirection::Input => "input_port",
        PortDirection::Output => "output_port",
        PortDirection::Inout => "inout_port",
    };
    let mut e = Element::new(tag).attr("name", name);
    if let Some(t) = super::btcpp::type_to_btcpp(ty) {
        e.set("type", t);
    }
    // A null default means "optional, no value": BehaviorTree.CPP has no
    // way to say it, so there is no default attribute.
    if let Some(d) = default.filter(|d| !d.is_null()) {
        e.set("default", &value_text(d, ty).0);
    }
    e
}

/// A description as BehaviorTree.CPP writes a model's metadata.
fn metadata(description: &str) -> Element {
    let mut fields = Element::new("MetadataFields");
    fields.push(Element::new("Metadata").attr("description", description));
    fields
}

/// BehaviorTree.CPP's rule for port names (others are plain attributes).
fn btcpp_port_name(name: &str) -> bool {
    name.starts_with(|c: char| c.is_alphabetic())
        && !name.contains(|c: char| " \t\n\r<>&\"'/\\:*?|.".contains(c))
}

/// Whether a script uses `word` as a name (outside its string literals).
fn mentions(code: &str, word: &str) -> bool {
    let mut quote: Option<char> = None;
    let chars: Vec<char> = code.chars().collect();
    let w: Vec<char> = word.chars().collect();
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '\'' || c == '"' => quote = Some(c),
            None => {
                if chars[i..].starts_with(&w)
                    && (i == 0 || !ident(chars[i - 1]))
                    && chars.get(i + w.len()).is_none_or(|&c| !ident(c))
                {
                    return true;
                }
            }
        }
        i += 1;
    }
    false
}

fn file_of(location: &str) -> String {
    split_location(location).0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::Registry;

    fn export(yaml: &str) -> Exported {
        let set = TreeSet::load_str(yaml, "t.yaml", &Registry::with_builtins(), None).unwrap();
        let text = yaml.to_string();
        export_xml(&set, &move |_| Some(text.clone()))
    }

    #[test]
    fn writes_btcpp_nodes_conditions_and_remapping() {
        let out = export(
            "main: Main\ntrees:\n  Main:\n    root:\n      Sequence:\n        name: top\n        children:\n          - Script: { code: \"a := 1\", _skipIf: \"a > 2 && b\" }\n          - Inner: { x: \"{a}\", _autoremap: true }\n  Inner:\n    ports:\n      x: { type: int, default: 3, description: \"the <x>\" }\n    root:\n      Fail: { reason: Nope }\n",
        );
        let doc = roxmltree::Document::parse(&out.xml).unwrap();
        let root = doc.root_element();
        assert_eq!(root.attribute("BTCPP_format"), Some("4"));
        assert_eq!(root.attribute("main_tree_to_execute"), Some("Main"));
        let seq = doc
            .descendants()
            .find(|n| n.has_tag_name("Sequence"))
            .unwrap();
        assert_eq!(seq.attribute("name"), Some("top"));
        let script = doc
            .descendants()
            .find(|n| n.has_tag_name("Script"))
            .unwrap();
        assert_eq!(script.attribute("_skipIf"), Some("a > 2 && b"));
        let sub = seq.children().find(|n| n.has_tag_name("SubTree")).unwrap();
        assert_eq!(sub.attribute("ID"), Some("Inner"));
        assert_eq!(sub.attribute("x"), Some("{a}"));
        assert_eq!(sub.attribute("_autoremap"), Some("true"));
        let model = doc
            .descendants()
            .find(|n| n.has_tag_name("TreeNodesModel"))
            .unwrap();
        let fail = model
            .children()
            .find(|n| n.attribute("ID") == Some("Fail"))
            .unwrap();
        assert!(fail.has_tag_name("Action"));
        let port = model
            .descendants()
            .find(|n| n.has_tag_name("input_port") && n.attribute("name") == Some("x"))
            .unwrap();
        assert_eq!(port.attribute("type"), Some("int"));
        assert_eq!(port.attribute("default"), Some("3"));
        assert_eq!(port.attribute("description"), Some("the <x>"));
        assert!(
            out.issues
                .iter()
                .any(|i| i.kind == IssueKind::JambOnly && i.message.contains("Fail")),
            "{:?}",
            out.issues
        );
    }

    #[test]
    fn comments_go_before_their_node_and_aliases_are_reported() {
        let out = export(
            "# head\ntrees:\n  Main:\n    root:\n      Sequence:\n        # first\n        - AlwaysSuccess: &ok {}\n        - AlwaysSuccess: *ok\n# tail\n",
        );
        let doc = roxmltree::Document::parse(&out.xml).unwrap();
        let comments: Vec<&str> = doc
            .descendants()
            .filter(|n| n.is_comment())
            .filter_map(|n| n.text())
            .collect();
        assert_eq!(comments, vec![" head ", " first ", " tail "]);
        let first = doc
            .descendants()
            .find(|n| n.text() == Some(" first "))
            .unwrap();
        assert_eq!(first.parent().unwrap().tag_name().name(), "Sequence");
        assert!(
            out.issues.iter().any(|i| i.location == "t.yaml:8:26"),
            "{:?}",
            out.issues
        );
    }

    #[test]
    fn btcpp_nodes_keep_their_names_and_literal_queues_become_text() {
        let out = export(
            "trees:\n  Main:\n    root:\n      Sequence:\n        - LoopInt: { queue: [1, 2, 3], value: \"{v}\", child: AlwaysSuccess }\n        - LoopString: { queue: [\"a;b\"], child: AlwaysSuccess }\n        - Switch2: { variable: \"{v}\", case_1: 3, children: [AlwaysSuccess, AlwaysSuccess, AlwaysSuccess] }\n        - Precondition: { if: \"v == 3\", else: SKIPPED, child: AlwaysSuccess }\n        - TryCatch: { catch_on_halt: true, children: [AlwaysSuccess, AlwaysFailure] }\n",
        );
        let doc = roxmltree::Document::parse(&out.xml).unwrap();
        let find = |tag: &str| doc.descendants().find(|n| n.has_tag_name(tag)).unwrap();
        assert_eq!(find("LoopInt").attribute("queue"), Some("1;2;3"));
        assert_eq!(
            find("LoopString").attribute("queue"),
            Some("json:[\"a;b\"]")
        );
        assert!(
            out.issues
                .iter()
                .any(|i| i.message.contains("'a;b;c' text")),
            "{:?}",
            out.issues
        );
        assert_eq!(find("Switch2").attribute("case_1"), Some("3"));
        assert_eq!(
            find("Switch2")
                .children()
                .filter(|c| c.is_element())
                .count(),
            3
        );
        assert_eq!(find("Precondition").attribute("if"), Some("v == 3"));
        assert_eq!(find("TryCatch").attribute("catch_on_halt"), Some("true"));
        let model = find("TreeNodesModel");
        assert_eq!(
            model.children().filter(|c| c.is_element()).count(),
            0,
            "all are BT.CPP's own"
        );
    }

    #[test]
    fn names_in_scripts() {
        assert!(mentions("last_failure != GripperSlipped", "last_failure"));
        assert!(!mentions("x := 'last_failure'", "last_failure"));
        assert!(!mentions("my_last_failure := 1", "last_failure"));
    }
}

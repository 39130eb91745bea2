//! Checks of parsed trees against the registry: ports, parameter values,
//! child counts, blackboard entry types and subtree cycles.

use std::collections::{BTreeMap, HashMap};

use crate::bt::conditions::ConditionKind;
use crate::bt::leaf::PortBindings;
use crate::bt::ports::{entry_reference, PortDirection, PortSpec, PortType, PortValue};
use crate::bt::registry::{Category, Registry};
use crate::bt::script::Script;
use crate::bt::yaml::{Mark, YamlNode};

use super::ast::{NodeDef, TreeDef};
use super::error::{did_you_mean, Diagnostics};
use super::resolved::{ResolvedNode, ResolvedTree};

/// Where an entry was used with a declared type, for conflict messages.
struct EntryUse {
    ty: PortType,
    file: usize,
    mark: Mark,
    what: String,
}

pub struct Validator<'a> {
    pub registry: &'a Registry,
    pub trees: &'a BTreeMap<String, TreeDef>,
    pub files: &'a [String],
}

impl Validator<'_> {
    pub fn tree(&self, def: &TreeDef, diag: &mut Diagnostics) -> Option<ResolvedTree> {
        let mut uses: HashMap<String, Vec<EntryUse>> = HashMap::new();
        for port in &def.ports {
            uses.entry(port.name.clone()).or_default().push(EntryUse {
                ty: port.ty.clone(),
                file: def.file,
                mark: port.mark,
                what: format!("port '{}' of tree '{}'", port.name, def.name),
            });
        }
        let root = self.node(&def.root, &mut uses, diag);
        self.check_entry_types(&uses, diag);
        Some(ResolvedTree {
            name: def.name.clone(),
            file: self.files[def.file].clone(),
            location: format!("{}:{}", self.files[def.file], def.mark),
            description: def.description.clone(),
            ports: def.ports.clone(),
            root: root?,
        })
    }

    fn node(
        &self,
        def: &NodeDef,
        uses: &mut HashMap<String, Vec<EntryUse>>,
        diag: &mut Diagnostics,
    ) -> Option<ResolvedNode> {
        let label = &self.files[def.file];
        let children: Vec<ResolvedNode> = def
            .children
            .iter()
            .filter_map(|c| self.node(c, uses, diag))
            .collect();
        let location = format!("{}:{}:{}", label, def.mark.line, def.mark.col);
        // A tree's name used as a node, or `SubTree: {id: Name}`.
        let subtree_id = if def.kind == "SubTree" {
            match def.arg("id").and_then(|a| a.value.as_str()) {
                Some(id) => Some(id.to_string()),
                None => {
                    diag.error(label, def.mark, "SubTree needs `id: TreeName`");
                    return None;
                }
            }
        } else if self.trees.contains_key(&def.kind)
            && self.registry.spec(&def.kind).is_none_or(|s| s.open_ports)
        {
            Some(def.kind.clone())
        } else {
            None
        };
        if let Some(id) = subtree_id {
            return self.subtree(def, &id, location, uses, diag);
        }
        let spec = self.registry.spec(&def.kind)?;
        if let Category::Control { min, max } = spec.category {
            let n = def.written_children;
            if n < min || max.is_some_and(|m| n > m) {
                let expected = match max {
                    Some(m) if m == min => format!("{min}"),
                    Some(m) => format!("{min} to {m}"),
                    None => format!("at least {min}"),
                };
                diag.error(
                    label,
                    def.mark,
                    format!("{} needs {expected} children, has {n}", def.kind),
                );
            }
        }
        let conditions = self.conditions(def, diag);
        let mut ports = PortBindings::default();
        for arg in &def.args {
            if ConditionKind::from_key(&arg.name).is_some() {
                continue;
            }
            let Some(port) = spec.find_port(&arg.name) else {
                if spec.open_ports {
                    let value = bind(&arg.value, &arg.name, &PortType::Any);
                    match value {
                        Ok(v) => {
                            ports.values.insert(arg.name.clone(), v);
                        }
                        Err(e) => diag.error(label, arg.value.mark, e),
                    }
                    continue;
                }
                let names: Vec<&str> = spec.ports.iter().map(|p| p.name.as_str()).collect();
                let known = if names.is_empty() {
                    format!("; {} has no ports", def.kind)
                } else {
                    format!("; its ports are: {}", names.join(", "))
                };
                diag.error(
                    label,
                    arg.mark,
                    format!(
                        "unknown port '{}' of '{}'{}{known}",
                        arg.name,
                        def.kind,
                        did_you_mean(&arg.name, names.iter().copied())
                    ),
                );
                continue;
            };
            match bind(&arg.value, &arg.name, &port.ty) {
                Ok(PortValue::Literal(_)) if port.direction == PortDirection::Output => diag.error(
                    label,
                    arg.value.mark,
                    format!(
                        "output port '{}' of '{}' must name a blackboard entry, like \"{{{}}}\"",
                        port.name, def.kind, port.name
                    ),
                ),
                Ok(value) => {
                    if let PortValue::Entry(key) = &value {
                        uses.entry(key.clone()).or_default().push(EntryUse {
                            ty: port.ty.clone(),
                            file: def.file,
                            mark: arg.value.mark,
                            what: format!("port '{}' of {}", port.name, def.kind),
                        });
                    }
                    if let (
                        PortValue::Literal(serde_json::Value::String(code)),
                        PortType::Named(ty),
                    ) = (&value, &port.ty)
                    {
                        if ty == "script" {
                            if let Err(e) = Script::parse(code) {
                                let (line, col) = script_position(&arg.value, e.offset);
                                diag.error(label, Mark { line, col }, format!("{}: {e}", def.kind));
                            }
                        }
                    }
                    ports.values.insert(port.name.clone(), value);
                }
                Err(e) => diag.error(
                    label,
                    arg.value.mark,
                    format!("port '{}' of '{}': {e}", port.name, def.kind),
                ),
            }
        }
        for port in &spec.ports {
            if ports.values.contains_key(&port.name) || def.arg(&port.name).is_some() {
                continue;
            }
            match &port.default {
                Some(v) => {
                    ports
                        .values
                        .insert(port.name.clone(), PortValue::Literal(v.clone()));
                }
                None if port.is_required() => diag.error(
                    label,
                    def.mark,
                    format!(
                        "'{}' is missing its required port '{}' ({})",
                        def.kind, port.name, port.ty
                    ),
                ),
                None => {}
            }
        }
        ports.specs = spec
            .ports
            .iter()
            .map(|p: &PortSpec| (p.name.clone(), p.clone()))
            .collect();
        Some(ResolvedNode {
            kind: def.kind.clone(),
            name: def.name.clone(),
            category: spec.category,
            location,
            ports,
            subtree: None,
            conditions,
            written: def.args.clone(),
            children,
        })
    }

    fn subtree(
        &self,
        def: &NodeDef,
        id: &str,
        location: String,
        uses: &mut HashMap<String, Vec<EntryUse>>,
        diag: &mut Diagnostics,
    ) -> Option<ResolvedNode> {
        let label = &self.files[def.file];
        let Some(target) = self.trees.get(id) else {
            let names: Vec<&str> = self.trees.keys().map(String::as_str).collect();
            diag.error(
                label,
                def.mark,
                format!("unknown tree '{id}'{}", did_you_mean(id, names)),
            );
            return None;
        };
        let conditions = self.conditions(def, diag);
        let mut ports = PortBindings::default();
        let mut auto_remap = false;
        for arg in &def.args {
            if ConditionKind::from_key(&arg.name).is_some() {
                continue;
            }
            match arg.name.as_str() {
                "id" if def.kind == "SubTree" => continue,
                "_autoremap" => {
                    match PortType::Bool.literal(&arg.value) {
                        Ok(v) => auto_remap = v.as_bool().unwrap_or(false),
                        Err(e) => diag.error(label, arg.value.mark, format!("_autoremap: {e}")),
                    }
                    continue;
                }
                _ => {}
            }
            let Some(port) = target.port(&arg.name) else {
                let names: Vec<&str> = target.ports.iter().map(|p| p.name.as_str()).collect();
                diag.error(
                    label,
                    arg.mark,
                    format!(
                        "tree '{id}' has no port '{}'{} (declare it under `ports:` of tree '{id}')",
                        arg.name,
                        did_you_mean(&arg.name, names)
                    ),
                );
                continue;
            };
            match bind(&arg.value, &arg.name, &port.ty) {
                Ok(value) => {
                    if let PortValue::Entry(key) = &value {
                        uses.entry(key.clone()).or_default().push(EntryUse {
                            ty: port.ty.clone(),
                            file: def.file,
                            mark: arg.value.mark,
                            what: format!("port '{}' of tree {id}", port.name),
                        });
                    }
                    ports.values.insert(port.name.clone(), value);
                }
                Err(e) => diag.error(
                    label,
                    arg.value.mark,
                    format!("port '{}' of tree '{id}': {e}", port.name),
                ),
            }
        }
        Some(ResolvedNode {
            kind: "SubTree".into(),
            name: def.name.clone(),
            category: Category::SubTree,
            location,
            ports,
            subtree: Some((id.to_string(), auto_remap)),
            conditions,
            written: def.args.clone(),
            children: Vec::new(),
        })
    }

    /// Parses the node's `_xxx` condition scripts, reporting syntax errors
    /// at their position in the file.
    fn conditions(&self, def: &NodeDef, diag: &mut Diagnostics) -> Vec<(ConditionKind, Script)> {
        let label = &self.files[def.file];
        let mut out = Vec::new();
        for arg in &def.args {
            let Some(kind) = ConditionKind::from_key(&arg.name) else {
                if arg.name.starts_with('_') && arg.name != "_autoremap" {
                    let keys = ConditionKind::ALL.map(|k| k.key());
                    diag.error(
                        label,
                        arg.mark,
                        format!(
                            "unknown condition '{}'{}",
                            arg.name,
                            did_you_mean(&arg.name, keys)
                        ),
                    );
                }
                continue;
            };
            let Some(code) = arg.value.as_str().filter(|_| !arg.value.is_null()) else {
                diag.error(
                    label,
                    arg.value.mark,
                    format!("{} takes a script", arg.name),
                );
                continue;
            };
            match Script::parse(code) {
                Ok(script) => out.push((kind, script)),
                Err(e) => {
                    let (line, col) = script_position(&arg.value, e.offset);
                    diag.error(label, Mark { line, col }, format!("{}: {e}", arg.name));
                }
            }
        }
        out
    }

    fn check_entry_types(&self, uses: &HashMap<String, Vec<EntryUse>>, diag: &mut Diagnostics) {
        let mut keys: Vec<&String> = uses.keys().collect();
        keys.sort();
        for key in keys {
            let list = &uses[key];
            // The first typed use fixes the entry's type, as BehaviorTree.CPP
            // creates the entry with the first port that names it. A string
            // entry feeds ports of any type (their reads convert the text), so
            // only a first use of another type can conflict.
            let Some(first) = list.iter().find(|u| u.ty != PortType::Any) else {
                continue;
            };
            if first.ty == PortType::String {
                continue;
            }
            for other in list {
                if !first.ty.compatible(&other.ty) {
                    diag.error(
                        &self.files[other.file],
                        other.mark,
                        format!(
                            "blackboard entry '{key}' is {} for {}, but {} for {} at {}:{}",
                            other.ty,
                            other.what,
                            first.ty,
                            first.what,
                            self.files[first.file],
                            first.mark
                        ),
                    );
                }
            }
        }
    }
}

/// Where a script's character offset lies in the file: exact for one-line
/// scalars, the scalar's start otherwise.
fn script_position(value: &YamlNode, offset: usize) -> (usize, usize) {
    let text = value.as_str().unwrap_or_default();
    let quoted = matches!(
        &value.kind,
        crate::bt::yaml::YamlKind::Scalar { plain: false, .. }
    );
    if text.contains('\n') {
        (value.mark.line, value.mark.col)
    } else {
        (
            value.mark.line,
            value.mark.col + offset + usize::from(quoted),
        )
    }
}

/// A written value as a port binding: `{key}` or a literal of the port's type.
fn bind(value: &crate::bt::yaml::YamlNode, port: &str, ty: &PortType) -> Result<PortValue, String> {
    if let (Some(text), true) = (value.as_str(), !value.is_null()) {
        if let Some(key) = entry_reference(text, port) {
            return Ok(PortValue::Entry(key.to_string()));
        }
        if text.trim_start().starts_with('{') && text.trim_end().ends_with('}') {
            return Err(format!(
                "'{text}' is not a valid entry reference (write {{key}} with a plain name)"
            ));
        }
    }
    ty.literal(value).map(PortValue::Literal)
}

/// Finds cycles among trees that use each other; reports each at the node
/// that closes it.
pub fn check_cycles(trees: &BTreeMap<String, ResolvedTree>, diag: &mut Diagnostics) {
    fn uses(node: &ResolvedNode, out: &mut Vec<(String, String)>) {
        if let Some((tree, _)) = &node.subtree {
            out.push((tree.clone(), node.location.clone()));
        }
        for c in &node.children {
            uses(c, out);
        }
    }
    let edges: BTreeMap<&str, Vec<(String, String)>> = trees
        .iter()
        .map(|(name, t)| {
            let mut out = Vec::new();
            uses(&t.root, &mut out);
            (name.as_str(), out)
        })
        .collect();
    // 0 = unvisited, 1 = on the stack, 2 = done.
    let mut state: HashMap<&str, u8> = HashMap::new();
    fn dfs<'a>(
        name: &'a str,
        edges: &'a BTreeMap<&str, Vec<(String, String)>>,
        state: &mut HashMap<&'a str, u8>,
        stack: &mut Vec<&'a str>,
        diag: &mut Diagnostics,
    ) {
        state.insert(name, 1);
        stack.push(name);
        for (next, location) in edges.get(name).map(Vec::as_slice).unwrap_or_default() {
            match state.get(next.as_str()).copied().unwrap_or(0) {
                0 if edges.contains_key(next.as_str()) => {
                    let key = edges
                        .get_key_value(next.as_str())
                        .map(|(k, _)| *k)
                        .unwrap_or(name);
                    dfs(key, edges, state, stack, diag);
                }
                1 => {
                    let start = stack.iter().position(|s| *s == next).unwrap_or(0);
                    let mut cycle: Vec<&str> = stack[start..].to_vec();
                    cycle.push(next);
                    let (file, mark) = split_location(location);
                    diag.error(
                        &file,
                        mark,
                        format!("trees use each other in a cycle: {}", cycle.join(" -> ")),
                    );
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(name, 2);
    }
    for name in edges.keys() {
        if state.get(name).copied().unwrap_or(0) == 0 {
            dfs(name, &edges, &mut state, &mut Vec::new(), diag);
        }
    }
}

/// Two subtree calls in one tree with the same written `name:` would have
/// the same path (BehaviorTree.CPP's "Duplicate SubTree path", which Groot2
/// needs unique); each is reported at the second call. Calls without a
/// `name:` get distinct paths by position and are never reported.
pub fn check_subtree_names(trees: &BTreeMap<String, ResolvedTree>, diag: &mut Diagnostics) {
    fn walk<'a>(
        node: &'a ResolvedNode,
        tree: &str,
        seen: &mut HashMap<&'a str, &'a str>,
        diag: &mut Diagnostics,
    ) {
        if let (Some(name), Some(_)) = (&node.name, &node.subtree) {
            if let Some(first) = seen.insert(name, &node.location) {
                let (file, mark) = split_location(&node.location);
                diag.error(
                    &file,
                    mark,
                    format!(
                        "duplicate subtree name '{name}' in tree '{tree}' (also at {first}); \
                         give each subtree call its own `name:`"
                    ),
                );
            }
        }
        for c in &node.children {
            walk(c, tree, seen, diag);
        }
    }
    for (name, tree) in trees {
        walk(&tree.root, name, &mut HashMap::new(), diag);
    }
}

/// `file:line:column` split into the file and the position.
pub(crate) fn split_location(location: &str) -> (String, Mark) {
    let mut parts = location.rsplitn(3, ':');
    let col = parts.next().and_then(|c| c.parse().ok()).unwrap_or(0);
    let line = parts.next().and_then(|l| l.parse().ok()).unwrap_or(0);
    let file = parts.next().unwrap_or(location).to_string();
    (file, Mark { line, col })
}

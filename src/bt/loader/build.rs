//! Instantiating validated trees into runnable [`TreeNode`]s.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::clock::Clock;
use crate::bt::conditions::Conditions;
use crate::bt::decorator::SubTree;
use crate::bt::leaf::PortBindings;
use crate::bt::node::{Behavior, NodeInfo, TreeNode};
use crate::bt::ports::{PortType, PortValue};
use crate::bt::registry::{BuildArgs, Category, Registry, Role};
use crate::bt::script::Enums;

use super::resolved::{ResolvedNode, ResolvedTree};

/// What a leaf override sees of the node it may replace.
pub struct OverrideArgs<'a> {
    pub info: &'a NodeInfo,
    /// For a subtree call: the tree it calls, so a mock can replace every
    /// call of that tree whatever the call's instance name.
    pub subtree: Option<&'a str>,
    pub ports: &'a PortBindings,
    pub blackboard: &'a Arc<Blackboard>,
    pub enums: &'a Arc<Enums>,
}

/// Replaces leaves (and subtree nodes) by other behaviours, e.g. mocks.
pub type LeafOverride = dyn Fn(OverrideArgs<'_>) -> Option<Box<dyn Behavior>> + Send + Sync;

/// A failure to build a node (a builder refused its ports).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {message}")]
pub struct BuildError {
    pub location: String,
    pub message: String,
}

pub struct Builder<'a> {
    pub enums: Arc<Enums>,
    pub registry: &'a Registry,
    pub trees: &'a BTreeMap<String, ResolvedTree>,
    pub clock: Arc<dyn Clock>,
    pub leaf_override: Option<&'a LeafOverride>,
    pub next_id: usize,
}

impl Builder<'_> {
    /// Builds a tree's root in the scope `blackboard`, setting the tree's
    /// literal port defaults there for entries not set yet when `defaults`
    /// (not for an auto-remapped call: BehaviorTree.CPP applies no model
    /// default there, the parent's entries are the subtree's).
    pub fn tree(
        &mut self,
        name: &str,
        blackboard: &Arc<Blackboard>,
        path: &str,
        defaults: bool,
    ) -> Result<TreeNode, BuildError> {
        let tree = self.trees.get(name).ok_or_else(|| BuildError {
            location: String::new(),
            message: format!("unknown tree '{name}'"),
        })?;
        for port in &tree.ports {
            blackboard.declare(&port.name, &port.ty);
            let Some(default) = port
                .default
                .as_ref()
                .filter(|_| defaults && port.default_entry().is_none())
            else {
                continue;
            };
            if !blackboard.contains(&port.name) {
                blackboard
                    .set(&port.name, default.clone())
                    .map_err(|e| BuildError {
                        location: tree.location.clone(),
                        message: format!("default of port '{}': {e}", port.name),
                    })?;
            }
        }
        self.node(&tree.root, blackboard, path, 1)
    }

    /// Builds one node; `nth` > 1 marks the nth sibling of the same name,
    /// whose path gets a `#nth` suffix so every path is unique.
    fn node(
        &mut self,
        def: &ResolvedNode,
        blackboard: &Arc<Blackboard>,
        parent: &str,
        nth: usize,
    ) -> Result<TreeNode, BuildError> {
        let name = def.instance_name().to_string();
        let segment = if nth > 1 {
            format!("{name}#{nth}")
        } else {
            name.clone()
        };
        let path = if parent.is_empty() {
            segment
        } else {
            format!("{parent}/{segment}")
        };
        let info = NodeInfo {
            id: self.next_id,
            path: path.clone(),
            kind: def.kind.clone(),
            name,
            named: def.name.is_some(),
            is_leaf: matches!(def.category, Category::Leaf),
            role: Role::of(
                def.category,
                self.registry.spec(&def.kind).is_some_and(|s| s.condition),
            ),
            location: Some(def.location.clone()),
        };
        self.next_id += 1;
        if def.subtree.is_none() {
            declare_entries(def, blackboard);
        }
        let overridden = match (def.category, self.leaf_override) {
            (Category::Leaf | Category::SubTree, Some(f)) => f(OverrideArgs {
                info: &info,
                subtree: def.subtree.as_ref().map(|(tree, _)| tree.as_str()),
                ports: &def.ports,
                blackboard,
                enums: &self.enums,
            }),
            _ => None,
        };
        if let Some(behavior) = overridden {
            let info = NodeInfo {
                is_leaf: true,
                ..info
            };
            return Ok(self.finish(TreeNode::new(info, behavior), def, blackboard));
        }
        if let Some((tree, auto_remap)) = &def.subtree {
            let mut remap = HashMap::new();
            let mut literals = Vec::new();
            for (port, value) in &def.ports.values {
                match value {
                    PortValue::Entry(key) => {
                        remap.insert(port.clone(), key.clone());
                    }
                    PortValue::Literal(v) => literals.push((port.clone(), v.clone())),
                }
            }
            if !*auto_remap {
                let ports = self.trees.get(tree).map(|t| t.ports.as_slice());
                for port in ports.unwrap_or_default() {
                    if let (Some(key), false) =
                        (port.default_entry(), remap.contains_key(&port.name))
                    {
                        remap.insert(port.name.clone(), key.to_string());
                    }
                }
            }
            let scope = Blackboard::child(blackboard, remap, *auto_remap);
            for (port, value) in literals {
                scope.set_local(&port, value).map_err(|e| BuildError {
                    location: def.location.clone(),
                    message: format!("port '{port}': {e}"),
                })?;
            }
            let root = self.tree(tree, &scope, &path, !*auto_remap)?;
            return Ok(self.finish(
                TreeNode::new(info, Box::new(SubTree::new(root))),
                def,
                blackboard,
            ));
        }
        let mut children = Vec::with_capacity(def.children.len());
        let mut seen: HashMap<&str, usize> = HashMap::new();
        for child in &def.children {
            let n = seen.entry(child.instance_name()).or_insert(0);
            *n += 1;
            let nth = *n;
            children.push(self.node(child, blackboard, &path, nth)?);
        }
        let builder = self.registry.builder(&def.kind).ok_or_else(|| BuildError {
            location: def.location.clone(),
            message: format!("unknown node kind '{}'", def.kind),
        })?;
        let behavior = builder(BuildArgs {
            info: Arc::new(info.clone()),
            ports: def.ports.clone(),
            children,
            blackboard: blackboard.clone(),
            clock: self.clock.clone(),
            enums: self.enums.clone(),
        })
        .map_err(|message| BuildError {
            location: def.location.clone(),
            message: format!("{}: {message}", def.kind),
        })?;
        Ok(self.finish(TreeNode::new(info, behavior), def, blackboard))
    }

    /// Attaches the node's scope and its pre/post conditions.
    fn finish(&self, node: TreeNode, def: &ResolvedNode, blackboard: &Arc<Blackboard>) -> TreeNode {
        let node = node.with_scope(blackboard.clone());
        if def.conditions.is_empty() {
            return node;
        }
        node.with_conditions(Conditions::new(
            def.conditions.clone(),
            blackboard.clone(),
            self.enums.clone(),
        ))
    }
}

/// Creates, empty, every entry the node's ports name, typed by the ports, as
/// BehaviorTree.CPP does when it builds a tree: a script may then assign one
/// with `=`, and its first typed use fixes its type.
fn declare_entries(def: &ResolvedNode, blackboard: &Blackboard) {
    for (port, value) in &def.ports.values {
        if let PortValue::Entry(key) = value {
            let ty = def.ports.specs.get(port).map(|s| &s.ty);
            blackboard.declare(key, ty.unwrap_or(&PortType::Any));
        }
    }
}

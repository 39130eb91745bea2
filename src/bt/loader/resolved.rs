//! The validated form of trees: every node's kind known, every port bound.

use crate::bt::conditions::ConditionKind;
use crate::bt::leaf::PortBindings;
use crate::bt::registry::Category;
use crate::bt::script::Script;

use super::ast::{Arg, TreePort};

/// A node ready to build.
#[derive(Debug, Clone)]
pub struct ResolvedNode {
    pub kind: String,
    pub name: Option<String>,
    pub category: Category,
    /// `file:line:column` of the node.
    pub location: String,
    pub ports: PortBindings,
    /// For a subtree node: the tree it instantiates and whether it auto-remaps.
    pub subtree: Option<(String, bool)>,
    /// Pre- and post-condition scripts (`_skipIf`, `_onSuccess`, ...).
    pub conditions: Vec<(ConditionKind, Script)>,
    /// Ports, parameters and conditions as written in the file, in order
    /// (`ports` also holds the defaults): what a writer of the tree keeps.
    pub written: Vec<Arg>,
    pub children: Vec<ResolvedNode>,
}

impl ResolvedNode {
    /// The instance name: the written `name:`, the subtree's tree, or the kind.
    pub fn instance_name(&self) -> &str {
        match (&self.name, &self.subtree) {
            (Some(n), _) => n,
            (None, Some((tree, _))) => tree,
            (None, None) => &self.kind,
        }
    }

    /// Counts this node and its descendants (subtrees not expanded).
    pub fn count(&self) -> usize {
        1 + self.children.iter().map(ResolvedNode::count).sum::<usize>()
    }
}

/// A validated tree.
#[derive(Debug, Clone)]
pub struct ResolvedTree {
    pub name: String,
    pub file: String,
    /// `file:line:column` of the tree's name.
    pub location: String,
    pub description: String,
    pub ports: Vec<TreePort>,
    pub root: ResolvedNode,
}

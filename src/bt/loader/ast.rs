//! The parsed, not yet validated form of tree files.

use crate::bt::ports::{PortDirection, PortType, Value};
use crate::bt::yaml::{Mark, YamlNode};

/// One `key: value` written in a node's body (a port or a parameter).
#[derive(Debug, Clone)]
pub struct Arg {
    pub name: String,
    pub mark: Mark,
    pub value: YamlNode,
}

/// One node as written.
#[derive(Debug, Clone)]
pub struct NodeDef {
    pub kind: String,
    pub name: Option<String>,
    pub file: usize,
    pub mark: Mark,
    pub args: Vec<Arg>,
    pub children: Vec<NodeDef>,
    /// Children as written, including any that failed to parse.
    pub written_children: usize,
}

impl NodeDef {
    pub fn arg(&self, name: &str) -> Option<&Arg> {
        self.args.iter().find(|a| a.name == name)
    }
}

/// A declared port of a tree (its inputs and outputs as a subtree).
#[derive(Debug, Clone)]
pub struct TreePort {
    pub name: String,
    /// Whether the tree reads the entry, writes it back to its caller, or both
    /// (documentation and exports; subtree entries are remapped either way).
    pub direction: PortDirection,
    pub ty: PortType,
    pub default: Option<Value>,
    pub description: String,
    pub mark: Mark,
}

/// One named tree.
#[derive(Debug, Clone)]
pub struct TreeDef {
    pub name: String,
    pub file: usize,
    pub mark: Mark,
    pub description: String,
    pub ports: Vec<TreePort>,
    pub root: NodeDef,
}

impl TreePort {
    /// The parent entry a default `{key}` names: an output of a subtree that
    /// its node does not bind writes there (BehaviorTree.CPP's
    /// `default="{key}"`).
    pub fn default_entry(&self) -> Option<&str> {
        match &self.default {
            Some(Value::String(text)) => crate::bt::ports::entry_reference(text, &self.name),
            _ => None,
        }
    }
}

impl TreeDef {
    pub fn port(&self, name: &str) -> Option<&TreePort> {
        self.ports.iter().find(|p| p.name == name)
    }
}

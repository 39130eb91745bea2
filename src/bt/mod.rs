//! The behaviour-tree engine. It knows nothing about robots: nodes, the
//! blackboard, async leaves, YAML tree files, traces and tree tests.
//!
//! Semantics follow BehaviorTree.CPP v4 (names, parameters, halting).

pub mod blackboard;
pub mod btcpp;
mod builtins;
pub mod clock;
pub mod conditions;
pub mod control;
pub mod decorator;
pub mod export_xml;
pub mod import_xml;
pub mod leaf;
pub mod loader;
pub mod manifest;
pub mod node;
pub mod param;
pub mod ports;
pub mod registry;
pub mod schema;
pub mod script;
pub mod status;
pub mod testing;
pub mod trace;
pub mod tree;
pub mod visual;
pub mod xml_writer;
pub mod yaml;

pub use blackboard::Blackboard;
pub use clock::{Clock, SystemClock, VirtualClock};
pub use leaf::{FnSkill, LeafContext, LeafFuture, LeafResult, Skill};
pub use loader::{BuildOptions, LoadErrors, TreeSet};
pub use node::{Behavior, NodeInfo, TickContext, TreeNode};
pub use ports::{PortDirection, PortSpec, PortType, PortValue, Value};
pub use registry::{Category, NodeSpec, Registry, Role};
pub use status::{Failure, Status};
pub use trace::{Observer, TraceEvent};
pub use tree::Tree;

#[cfg(test)]
mod tests;

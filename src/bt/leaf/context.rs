use std::collections::HashMap;
use std::sync::Arc;
use std::time::Duration;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::bt::blackboard::Blackboard;
use crate::bt::clock::Clock;
use crate::bt::node::NodeInfo;
use crate::bt::param::decode;
use crate::bt::ports::{PortSpec, PortValue, Value};
use crate::bt::status::Failure;

/// What each port of one leaf instance is bound to, with its declaration.
#[derive(Debug, Clone, Default)]
pub struct PortBindings {
    pub values: HashMap<String, PortValue>,
    pub specs: HashMap<String, PortSpec>,
}

/// A leaf's typed access to its ports, the tree clock and its identity.
/// Cheap to clone, and `'static`, so a skill's future can own one.
#[derive(Clone)]
pub struct LeafContext {
    blackboard: Arc<Blackboard>,
    ports: Arc<PortBindings>,
    node: Arc<NodeInfo>,
    clock: Arc<dyn Clock>,
}

impl LeafContext {
    pub fn new(
        blackboard: Arc<Blackboard>,
        ports: Arc<PortBindings>,
        node: Arc<NodeInfo>,
        clock: Arc<dyn Clock>,
    ) -> Self {
        LeafContext {
            blackboard,
            ports,
            node,
            clock,
        }
    }

    pub fn node(&self) -> &NodeInfo {
        &self.node
    }

    /// The tree clock's time now.
    pub fn now(&self) -> Duration {
        self.clock.now()
    }

    pub fn blackboard(&self) -> &Arc<Blackboard> {
        &self.blackboard
    }

    /// The raw value of an input port, or `None` when it is unbound, has no
    /// default, or names an entry that is not set.
    pub fn input_value(&self, port: &str) -> Option<Value> {
        match self.ports.values.get(port)? {
            PortValue::Literal(v) => Some(v.clone()),
            PortValue::Entry(key) => self.blackboard.get(key),
        }
    }

    /// Reads an input port as `T`. Missing values and type mismatches are
    /// failures with reasons `MissingInput` and `PortType`.
    pub fn input<T: DeserializeOwned>(&self, port: &str) -> Result<T, Failure> {
        let value = self.input_value(port).ok_or_else(|| self.missing(port))?;
        let key = match self.ports.values.get(port) {
            Some(PortValue::Entry(key)) => key.as_str(),
            _ => port,
        };
        decode(port, key, value)
    }

    /// Reads an optional input port: `None` when it has no value.
    pub fn input_opt<T: DeserializeOwned>(&self, port: &str) -> Result<Option<T>, Failure> {
        match self.input_value(port) {
            None | Some(Value::Null) => Ok(None),
            Some(_) => self.input(port).map(Some),
        }
    }

    /// Writes an output port. An output bound to a literal or left unbound is
    /// ignored (nobody reads it), as in BehaviorTree.CPP.
    pub fn set_output<T: Serialize>(&self, port: &str, value: T) -> Result<(), Failure> {
        let value = serde_json::to_value(value).map_err(|e| {
            Failure::new("PortType", format!("output '{port}' cannot be stored: {e}"))
        })?;
        if let Some(spec) = self.ports.specs.get(port) {
            if !spec.ty.accepts(&value) {
                return Err(Failure::new(
                    "PortType",
                    format!("output '{port}' expects {}, got {value}", spec.ty),
                ));
            }
        }
        if let Some(PortValue::Entry(key)) = self.ports.values.get(port) {
            self.blackboard
                .set(key, value)
                .map_err(|e| Failure::new("PortType", format!("output '{port}': {e}")))?;
        }
        Ok(())
    }

    fn missing(&self, port: &str) -> Failure {
        let detail = match self.ports.values.get(port) {
            Some(PortValue::Entry(key)) => format!("blackboard entry '{key}' is not set"),
            _ => "the port is not bound".to_string(),
        };
        Failure::new(
            "MissingInput",
            format!("{}: input '{port}': {detail}", self.node.path),
        )
    }
}

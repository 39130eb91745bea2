//! Parameters of built-in nodes: a literal fixed at load time, or a `{key}`
//! blackboard entry read when the node needs it.

use serde::de::DeserializeOwned;

use super::blackboard::Blackboard;
use super::ports::{PortValue, Value};
use super::status::{Failure, Status};

#[derive(Debug, Clone, PartialEq)]
pub enum Param<T> {
    Value(T),
    Entry { key: String, port: String },
}

impl<T: DeserializeOwned + Clone> Param<T> {
    /// Converts a port binding; a literal must already have the right type.
    pub fn from_port(port: &str, value: &PortValue) -> Result<Self, String> {
        match value {
            PortValue::Literal(v) => serde_json::from_value(v.clone())
                .map(Param::Value)
                .map_err(|e| format!("parameter '{port}': {e}")),
            PortValue::Entry(key) => Ok(Param::Entry {
                key: key.clone(),
                port: port.to_string(),
            }),
        }
    }

    /// The parameter's value now.
    pub fn get(&self, blackboard: &Blackboard) -> Result<T, Failure> {
        match self {
            Param::Value(v) => Ok(v.clone()),
            Param::Entry { key, port } => {
                let value = blackboard.get(key).ok_or_else(|| {
                    Failure::new(
                        "MissingInput",
                        format!("parameter '{port}': blackboard entry '{key}' is not set"),
                    )
                })?;
                decode(port, key, value)
            }
        }
    }
}

/// Reads a blackboard value as `T`, accepting numbers written as strings
/// (values set from the command line arrive as text).
pub fn decode<T: DeserializeOwned>(port: &str, key: &str, value: Value) -> Result<T, Failure> {
    match serde_json::from_value::<T>(value.clone()) {
        Ok(v) => Ok(v),
        Err(first) => {
            if let Value::String(text) = &value {
                let reparsed = crate::bt::yaml::plain_scalar_value(text);
                if reparsed != value {
                    if let Ok(v) = serde_json::from_value::<T>(reparsed) {
                        return Ok(v);
                    }
                }
            }
            Err(Failure::new(
                "PortType",
                format!("port '{port}' (entry '{key}'): {first}"),
            ))
        }
    }
}

/// A status a node returns instead of ticking its child (`Precondition`'s
/// `else`, the loops' `if_empty`), spelled as BehaviorTree.CPP and the
/// scripts spell it; `IDLE` is refused because no tick may return it.
pub fn returned_status(port: &str, text: &str) -> Result<Status, String> {
    match text.trim() {
        "SUCCESS" => Ok(Status::Success),
        "FAILURE" => Ok(Status::Failure),
        "SKIPPED" => Ok(Status::Skipped),
        "RUNNING" => Ok(Status::Running),
        _ => Err(format!(
            "{port}: '{text}' is not SUCCESS, FAILURE, SKIPPED or RUNNING"
        )),
    }
}

/// A status parameter: a literal is checked when the tree is built, an
/// entry when it is read.
#[derive(Debug, Clone, PartialEq)]
pub struct StatusParam {
    port: String,
    text: Param<String>,
}

impl StatusParam {
    pub fn from_port(port: &str, value: &PortValue) -> Result<Self, String> {
        let text: Param<String> = Param::from_port(port, value)?;
        if let Param::Value(literal) = &text {
            returned_status(port, literal)?;
        }
        Ok(StatusParam {
            port: port.to_string(),
            text,
        })
    }

    pub fn get(&self, blackboard: &Blackboard) -> Result<Status, Failure> {
        let text = self.text.get(blackboard)?;
        returned_status(&self.port, &text).map_err(|e| Failure::new("InvalidParameter", e))
    }
}

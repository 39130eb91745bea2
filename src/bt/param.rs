//! Parameters of built-in nodes: a literal fixed at load time, or a `{key}`
//! blackboard entry read when the node needs it.

use serde::de::DeserializeOwned;

use super::blackboard::Blackboard;
use super::ports::{PortValue, Value};
use super::status::Failure;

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

//! Port declarations, port types and the values bound to ports.
//!
//! Blackboard values are JSON-like ([`Value`]) so any serde type can travel
//! through a port and scenario files can write them as plain YAML.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::yaml::YamlNode;

pub use serde_json::Value;

/// The type of a port. Built-in names are `any`, `bool`, `int`, `float`,
/// `string`, `list` and `map`; any other name (for example `Pose` or
/// `Detections`) is a named structured type, checked by name.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
pub enum PortType {
    #[default]
    Any,
    Bool,
    Int,
    Float,
    String,
    List,
    Map,
    Named(std::string::String),
}

impl PortType {
    pub fn parse(name: &str) -> PortType {
        match name {
            "any" | "" => PortType::Any,
            "bool" => PortType::Bool,
            "int" => PortType::Int,
            "float" | "double" => PortType::Float,
            "string" | "str" => PortType::String,
            "list" => PortType::List,
            "map" => PortType::Map,
            other => PortType::Named(other.to_string()),
        }
    }

    pub fn name(&self) -> &str {
        match self {
            PortType::Any => "any",
            PortType::Bool => "bool",
            PortType::Int => "int",
            PortType::Float => "float",
            PortType::String => "string",
            PortType::List => "list",
            PortType::Map => "map",
            PortType::Named(n) => n,
        }
    }

    /// Two ports bound to one blackboard entry must agree on its type;
    /// `any` agrees with everything, and an `int` may feed a `float`.
    pub fn compatible(&self, other: &PortType) -> bool {
        match (self, other) {
            (PortType::Any, _) | (_, PortType::Any) => true,
            (PortType::Int, PortType::Float) | (PortType::Float, PortType::Int) => true,
            (a, b) => a == b,
        }
    }

    /// Whether a value fits this type (named types accept structured values).
    pub fn accepts(&self, value: &Value) -> bool {
        match self {
            PortType::Any | PortType::Named(_) => true,
            PortType::Bool => value.is_boolean(),
            PortType::Int => value.is_i64() || value.is_u64(),
            PortType::Float => value.is_number(),
            PortType::String => value.is_string(),
            PortType::List => value.is_array(),
            PortType::Map => value.is_object(),
        }
    }

    /// Reads a literal written in a tree file as a value of this type.
    pub fn literal(&self, node: &YamlNode) -> Result<Value, String> {
        let text = node.as_str();
        match (self, text) {
            (PortType::String, Some(t)) => Ok(Value::String(t.to_string())),
            (PortType::Int, Some(t)) => t
                .trim()
                .parse::<i64>()
                .map(Value::from)
                .map_err(|_| format!("expected an integer, found '{t}'")),
            (PortType::Float, Some(t)) => match t.trim().parse::<f64>() {
                Ok(f) if f.is_finite() => Ok(Value::from(f)),
                _ => Err(format!("expected a number, found '{t}'")),
            },
            (PortType::Bool, Some(t)) => match t.trim() {
                "true" | "True" | "TRUE" => Ok(Value::Bool(true)),
                "false" | "False" | "FALSE" => Ok(Value::Bool(false)),
                _ => Err(format!("expected true or false, found '{t}'")),
            },
            (PortType::Bool | PortType::Int | PortType::Float | PortType::String, None) => Err(
                format!("expected {}, found {}", self.describe(), node.shape()),
            ),
            _ => {
                let value = node.to_value();
                if self.accepts(&value) {
                    Ok(value)
                } else {
                    Err(format!(
                        "expected {}, found {}",
                        self.describe(),
                        node.shape()
                    ))
                }
            }
        }
    }

    fn describe(&self) -> String {
        match self {
            PortType::List => "a list".into(),
            PortType::Map => "a mapping".into(),
            other => format!("a {}", other.name()),
        }
    }
}

impl fmt::Display for PortType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for PortType {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for PortType {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = std::string::String::deserialize(d)?;
        Ok(PortType::parse(&name))
    }
}

/// Whether a port is read, written, or both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PortDirection {
    #[default]
    Input,
    Output,
    #[serde(alias = "in_out")]
    Inout,
}

/// One declared port of a node kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PortSpec {
    pub name: std::string::String,
    #[serde(default)]
    pub direction: PortDirection,
    #[serde(default, rename = "type")]
    pub ty: PortType,
    /// The value used when a tree does not bind the port. An input without a
    /// default is required.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default: Option<Value>,
    #[serde(default, skip_serializing_if = "std::string::String::is_empty")]
    pub description: std::string::String,
}

impl PortSpec {
    pub fn input(name: &str, ty: PortType) -> Self {
        PortSpec {
            name: name.into(),
            direction: PortDirection::Input,
            ty,
            default: None,
            description: std::string::String::new(),
        }
    }

    pub fn output(name: &str, ty: PortType) -> Self {
        PortSpec {
            direction: PortDirection::Output,
            ..PortSpec::input(name, ty)
        }
    }

    pub fn with_default(mut self, value: impl Into<Value>) -> Self {
        self.default = Some(value.into());
        self
    }

    pub fn describe(mut self, text: &str) -> Self {
        self.description = text.into();
        self
    }

    /// Whether a tree must bind this port.
    pub fn is_required(&self) -> bool {
        self.direction != PortDirection::Output && self.default.is_none()
    }
}

/// What a port is bound to: a literal, or a blackboard entry written `{key}`.
#[derive(Debug, Clone, PartialEq)]
pub enum PortValue {
    Literal(Value),
    Entry(std::string::String),
}

/// The blackboard key of a `{key}` reference; `{=}` means the port's own name.
pub fn entry_reference<'a>(text: &'a str, port: &'a str) -> Option<&'a str> {
    let inner = text.trim().strip_prefix('{')?.strip_suffix('}')?.trim();
    if inner == "=" {
        return Some(port);
    }
    let valid = !inner.is_empty()
        && inner
            .chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '_' | '@' | '.' | '-'));
    valid.then_some(inner)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::yaml::parse_documents;

    fn node(text: &str) -> YamlNode {
        parse_documents(text).unwrap().remove(0)
    }

    #[test]
    fn literals_parse_into_the_port_type() {
        assert_eq!(PortType::Int.literal(&node("3")).unwrap(), Value::from(3));
        assert_eq!(
            PortType::Float.literal(&node("3")).unwrap(),
            Value::from(3.0)
        );
        assert_eq!(
            PortType::String.literal(&node("3")).unwrap(),
            Value::from("3")
        );
        assert!(PortType::Int.literal(&node("three")).is_err());
        assert!(PortType::Float.literal(&node("nan")).is_err());
        assert!(PortType::Bool.literal(&node("[1]")).is_err());
        assert_eq!(
            PortType::Named("Pose".into())
                .literal(&node("{x: 1}"))
                .unwrap(),
            serde_json::json!({"x": 1})
        );
    }

    #[test]
    fn references() {
        assert_eq!(entry_reference("{grasp}", "target"), Some("grasp"));
        assert_eq!(entry_reference(" { grasp } ", "target"), Some("grasp"));
        assert_eq!(entry_reference("{=}", "target"), Some("target"));
        assert_eq!(entry_reference("grasp", "target"), None);
        assert_eq!(entry_reference("{a b}", "target"), None);
    }

    #[test]
    fn compatibility() {
        assert!(PortType::Int.compatible(&PortType::Float));
        assert!(PortType::Any.compatible(&PortType::Named("Pose".into())));
        assert!(!PortType::String.compatible(&PortType::Float));
    }
}

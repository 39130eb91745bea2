//! A JSON Schema (draft-07) of the tree file format with every registered
//! node kind and its ports, for editors that complete and check YAML as
//! people type (e.g. the YAML language server's `# yaml-language-server:
//! $schema=...` comment).

use serde_json::{json, Map, Value};

use super::conditions::ConditionKind;
use super::ports::{PortDirection, PortSpec, PortType};
use super::registry::{Category, NodeSpec, Registry};

fn entry_ref() -> Value {
    json!({ "type": "string", "pattern": "^\\s*\\{\\s*[^{}\\s]+\\s*\\}\\s*$", "description": "a blackboard entry, {key}" })
}

fn port_schema(port: &PortSpec) -> Value {
    let literal = match &port.ty {
        PortType::Bool => json!({ "type": "boolean" }),
        PortType::Int => json!({ "type": "integer" }),
        PortType::Float => json!({ "type": "number" }),
        PortType::String => json!({ "type": "string" }),
        PortType::List => json!({ "type": "array" }),
        PortType::Map => json!({ "type": "object" }),
        PortType::Any | PortType::Named(_) => json!({}),
    };
    let mut description = format!("{} ({})", port.description, port.ty);
    if let Some(d) = &port.default {
        description.push_str(&format!(", default {d}"));
    }
    let mut schema = if port.direction == PortDirection::Output {
        entry_ref()
    } else if matches!(
        port.ty,
        PortType::Any | PortType::Named(_) | PortType::String
    ) {
        literal
    } else {
        json!({ "anyOf": [literal, entry_ref()] })
    };
    if let Value::Object(map) = &mut schema {
        map.insert(
            "description".into(),
            Value::String(description.trim().to_string()),
        );
    }
    schema
}

/// The keys every node body may have besides its ports.
fn common_keys(props: &mut Map<String, Value>) {
    props.insert(
        "name".into(),
        json!({ "type": "string", "description": "instance name (for traces and mocks)" }),
    );
    for kind in ConditionKind::ALL {
        props.insert(
            kind.key().into(),
            json!({ "type": "string", "description": "a script (pre/post condition)" }),
        );
    }
}

fn body_schema(spec: &NodeSpec) -> Value {
    let mut props = Map::new();
    common_keys(&mut props);
    for p in &spec.ports {
        props.insert(p.name.clone(), port_schema(p));
    }
    let required: Vec<&str> = spec
        .ports
        .iter()
        .filter(|p| p.is_required())
        .map(|p| p.name.as_str())
        .collect();
    match spec.category {
        Category::Control { .. } => {
            props.insert(
                "children".into(),
                json!({ "type": "array", "items": { "$ref": "#/definitions/node" } }),
            );
            json!({ "oneOf": [
                { "type": "array", "items": { "$ref": "#/definitions/node" } },
                { "type": "object", "properties": props, "required": ["children"], "additionalProperties": false }
            ]})
        }
        Category::Decorator => {
            props.insert("child".into(), json!({ "$ref": "#/definitions/node" }));
            let mut required = required;
            required.push("child");
            json!({ "anyOf": [
                { "type": "object", "properties": props, "required": required, "additionalProperties": false },
                { "$ref": "#/definitions/node" }
            ]})
        }
        Category::Leaf => {
            let object = if spec.open_ports {
                json!({ "type": "object" })
            } else {
                json!({ "type": "object", "properties": props, "required": required, "additionalProperties": false })
            };
            if required.is_empty() {
                json!({ "oneOf": [{ "type": "null" }, object] })
            } else {
                object
            }
        }
        Category::SubTree => {
            props.insert("_autoremap".into(), json!({ "type": "boolean" }));
            json!({ "type": "object", "properties": props, "required": ["id"] })
        }
    }
}

/// The schema for tree files with the kinds of `registry`.
pub fn tree_schema(registry: &Registry) -> Value {
    let mut definitions = Map::new();
    let mut alternatives = vec![
        json!({ "type": "string", "description": "a leaf without ports, or a tree used as a node" }),
    ];
    let kinds: Vec<&str> = registry.specs().map(|s| s.kind.as_str()).collect();
    for spec in registry.specs() {
        let key = format!("kind_{}", spec.kind);
        let mut node = json!({
            "type": "object",
            "properties": { spec.kind.clone(): body_schema(spec) },
            "required": [spec.kind],
            "additionalProperties": false,
            "description": spec.description,
        });
        if !spec.failures.is_empty() {
            node["description"] = Value::String(format!(
                "{} Fails with: {}.",
                spec.description,
                spec.failures.join(", ")
            ));
        }
        definitions.insert(key.clone(), node);
        alternatives.push(json!({ "$ref": format!("#/definitions/{key}") }));
    }
    let mut subtree_body = Map::new();
    common_keys(&mut subtree_body);
    alternatives.push(json!({
        "description": "another tree used as a node, its ports remapped",
        "type": "object",
        "minProperties": 1,
        "maxProperties": 1,
        "propertyNames": { "not": { "enum": kinds } },
        "additionalProperties": { "oneOf": [{ "type": "null" }, { "type": "object" }] }
    }));
    definitions.insert("node".into(), json!({ "anyOf": alternatives }));
    definitions.insert(
        "tree_port".into(),
        json!({ "anyOf": [
            { "type": "object", "properties": {
                "type": { "type": "string" }, "default": {}, "description": { "type": "string" },
                "direction": { "enum": ["input", "output", "inout"] } }, "additionalProperties": false },
            { "not": { "type": "object" } }
        ]}),
    );
    definitions.insert(
        "tree".into(),
        json!({
            "type": "object",
            "properties": {
                "description": { "type": "string" },
                "ports": { "type": ["object", "null"], "additionalProperties": { "$ref": "#/definitions/tree_port" } },
                "root": { "$ref": "#/definitions/node" }
            },
            "required": ["root"],
            "additionalProperties": false
        }),
    );
    json!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": "https://jamb.invalid/tree.schema.json",
        "title": "jamb tree file",
        "type": "object",
        "properties": {
            "main": { "type": "string", "description": "the tree to run" },
            "include": { "anyOf": [{ "type": "string" }, { "type": "array", "items": { "type": "string" } }] },
            "trees": { "type": "object", "additionalProperties": { "$ref": "#/definitions/tree" } }
        },
        "required": ["trees"],
        "additionalProperties": false,
        "definitions": definitions
    })
}

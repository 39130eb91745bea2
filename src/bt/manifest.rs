//! Node manifests: YAML declarations of leaf kinds (description, ports with
//! types and defaults, tunable parameters, failure reasons), one file each.
//!
//! ```yaml
//! name: ReachIK
//! description: Moves the hand to a target pose with whole-body IK.
//! ports:
//!   target: { type: Pose, description: the hand pose in odom }
//!   reached: { direction: output, type: bool }
//! parameters:
//!   position_tolerance_m: { type: float, default: 0.005 }
//! failures:
//!   IkUnreachable: no joint configuration reaches the target
//! ```
//! Parameters are input ports with defaults: a tree may override them per node.

use std::path::Path;

use indexmap::IndexMap;
use serde::Deserialize;

use super::ports::{PortDirection, PortSpec, PortType, Value};
use super::registry::{Category, NodeSpec};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ManifestFile {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    category: Option<String>,
    #[serde(default)]
    ports: IndexMap<String, PortEntry>,
    #[serde(default)]
    parameters: IndexMap<String, PortEntry>,
    #[serde(default)]
    failures: IndexMap<String, String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PortEntry {
    #[serde(default, rename = "type")]
    ty: Option<String>,
    #[serde(default)]
    direction: Option<PortDirection>,
    /// Present (even as `null`, meaning "optional, no value") or absent (required).
    #[serde(default, deserialize_with = "present")]
    default: Option<Value>,
    #[serde(default)]
    description: String,
}

/// Keeps an explicit `default: null` apart from a missing default.
fn present<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Value>, D::Error> {
    Value::deserialize(d).map(Some)
}

/// A manifest that could not be read.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct ManifestError {
    pub file: String,
    pub message: String,
}

fn port(name: &str, entry: PortEntry, parameter: bool) -> Result<PortSpec, String> {
    let ty = PortType::parse(entry.ty.as_deref().unwrap_or("any"));
    let direction = entry.direction.unwrap_or_default();
    if parameter && direction != PortDirection::Input {
        return Err(format!("parameter '{name}' must be an input"));
    }
    if parameter && entry.default.is_none() {
        return Err(format!("parameter '{name}' needs a default"));
    }
    if let Some(d) = &entry.default {
        if !d.is_null() && !ty.accepts(d) {
            return Err(format!("default of '{name}' is not a {ty}: {d}"));
        }
    }
    Ok(PortSpec {
        name: name.to_string(),
        direction,
        ty,
        default: entry.default,
        description: entry.description,
    })
}

/// Reads one manifest from text (`label` names it in errors).
pub fn parse_manifest(text: &str, label: &str) -> Result<NodeSpec, ManifestError> {
    let err = |message: String| ManifestError {
        file: label.to_string(),
        message,
    };
    let file: ManifestFile = serde_saphyr::from_str(text).map_err(|e| err(e.to_string()))?;
    let category = match file.category.as_deref() {
        None | Some("action") | Some("condition") | Some("leaf") => Category::Leaf,
        Some(other) => {
            return Err(err(format!(
                "category '{other}' is not a leaf category (action, condition)"
            )))
        }
    };
    let mut spec = NodeSpec::new(&file.name, category, file.description.trim());
    spec.condition = file.category.as_deref() == Some("condition");
    for (name, entry) in file.ports {
        spec.ports.push(port(&name, entry, false).map_err(err)?);
    }
    for (name, entry) in file.parameters {
        if spec.find_port(&name).is_some() {
            return Err(err(format!("'{name}' is both a port and a parameter")));
        }
        spec.ports.push(port(&name, entry, true).map_err(err)?);
    }
    spec.failures = file.failures.into_keys().collect();
    Ok(spec)
}

/// Reads every `*.yaml` manifest in a directory, sorted by file name.
pub fn load_manifests(dir: &Path) -> Result<Vec<NodeSpec>, Vec<ManifestError>> {
    let mut files: Vec<_> = match crate::files::list_files(dir) {
        Ok(entries) => entries
            .into_iter()
            .filter(|p| p.extension().is_some_and(|e| e == "yaml" || e == "yml"))
            .collect(),
        Err(e) => {
            return Err(vec![ManifestError {
                file: dir.display().to_string(),
                message: format!("cannot read directory: {e}"),
            }])
        }
    };
    files.sort();
    let mut specs = Vec::new();
    let mut errors = Vec::new();
    for path in files {
        let label = path.display().to_string();
        match crate::files::read_to_string(&path) {
            Ok(text) => match parse_manifest(&text, &label) {
                Ok(spec) => {
                    let stem = path
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or_default();
                    if stem != spec.kind {
                        errors.push(ManifestError {
                            file: label,
                            message: format!(
                                "declares '{}' but the file is named '{stem}'",
                                spec.kind
                            ),
                        });
                    } else {
                        specs.push(spec);
                    }
                }
                Err(e) => errors.push(e),
            },
            Err(e) => errors.push(ManifestError {
                file: label,
                message: e.to_string(),
            }),
        }
    }
    if errors.is_empty() {
        Ok(specs)
    } else {
        Err(errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_ports_parameters_and_failures() {
        let spec = parse_manifest(
            "name: ReachIK\ndescription: reach\nports:\n  target: {type: Pose}\n  reached: {direction: output, type: bool}\nparameters:\n  tol: {type: float, default: 0.005}\nfailures:\n  IkUnreachable: no solution\n",
            "ReachIK.yaml",
        )
        .unwrap();
        assert_eq!(spec.kind, "ReachIK");
        assert_eq!(spec.ports.len(), 3);
        assert!(spec.find_port("target").unwrap().is_required());
        assert!(!spec.find_port("tol").unwrap().is_required());
        assert_eq!(spec.failures, vec!["IkUnreachable".to_string()]);
        let optional = parse_manifest(
            "name: Y\nports:\n  a: {type: float, default: null}\n",
            "Y.yaml",
        )
        .unwrap();
        assert!(!optional.find_port("a").unwrap().is_required());
    }

    #[test]
    fn rejects_bad_manifests() {
        assert!(parse_manifest("name: X\nportz: {}\n", "X.yaml").is_err());
        assert!(parse_manifest("name: X\nparameters:\n  a: {type: float}\n", "X.yaml").is_err());
        assert!(parse_manifest(
            "name: X\nparameters:\n  a: {type: float, default: fast}\n",
            "X.yaml"
        )
        .is_err());
    }
}

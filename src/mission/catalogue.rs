//! The runnable trees and their ports, and the check a mission request from a mission
//! layer (HTTP, MQTT) passes before anything moves: a plain tree name inside the tree
//! directories, a tree that loads, and parameters the main tree's ports accept.

use serde::Serialize;

use super::config::is_plain_tree_name;
use super::{Executive, MissionError, Params, RunOptions};
use crate::bt::Value;

/// Why a mission request is refused before it starts.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RequestError {
    /// The tree name is not a plain name (a path, say).
    #[error("tree name '{0}' must be a plain name (letters, digits, _ and -)")]
    BadName(String),
    /// No tree of that name in the tree directories.
    #[error("no tree '{0}'")]
    UnknownTree(String),
    /// The tree file does not load, or names no such main tree.
    #[error("{0}")]
    TreeInvalid(String),
    /// A parameter the main tree's port refuses.
    #[error("{port}: {message}")]
    BadParam { port: String, message: String },
    /// The executive could not set the run up (the robot's side, not the request's).
    #[error("{0}")]
    Setup(String),
}

/// One port of a tree's main tree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PortInfo {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub default: Option<Value>,
    pub description: String,
}

/// One runnable tree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TreeInfo {
    /// The name a mission starts it by (its file name).
    pub name: String,
    /// The tree the file runs.
    pub main: String,
    pub ports: Vec<PortInfo>,
    /// Why the file does not load, when it does not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

fn options(main: Option<&str>) -> RunOptions {
    RunOptions {
        main: main.map(str::to_string),
        ..RunOptions::default()
    }
}

/// Every tree of the configured tree directories with its main tree's ports (`GET
/// /v1/trees`, the MQTT buttons).
pub fn list(executive: &Executive) -> Vec<TreeInfo> {
    executive
        .tree_names()
        .into_iter()
        .map(
            |name| match executive.prepare(&name, &Params::new(), &options(None)) {
                Ok((set, _, _)) => TreeInfo {
                    main: set.main.clone(),
                    ports: set
                        .main_tree()
                        .ports
                        .iter()
                        .map(|p| PortInfo {
                            name: p.name.clone(),
                            ty: p.ty.to_string(),
                            default: p.default.clone(),
                            description: p.description.clone(),
                        })
                        .collect(),
                    name,
                    error: None,
                },
                Err(e) => TreeInfo {
                    name,
                    main: String::new(),
                    ports: Vec::new(),
                    error: Some(e.to_string()),
                },
            },
        )
        .collect()
}

/// Checks a mission request: a plain name of a runnable tree that loads, and parameters
/// its main tree's ports accept.
pub fn check(
    executive: &Executive,
    tree: &str,
    main: Option<&str>,
    params: &Params,
) -> Result<(), RequestError> {
    if !is_plain_tree_name(tree) {
        return Err(RequestError::BadName(tree.escape_debug().to_string()));
    }
    if !executive.tree_names().iter().any(|n| n == tree) {
        return Err(RequestError::UnknownTree(tree.to_string()));
    }
    let (set, _, _) = match executive.prepare(tree, &Params::new(), &options(main)) {
        Ok(p) => p,
        Err(MissionError::Setup(e)) => return Err(RequestError::Setup(e)),
        Err(e) => return Err(RequestError::TreeInvalid(e.to_string())),
    };
    for (name, value) in params {
        set.check_params(&set.main, &[(name.clone(), value.clone())])
            .map_err(|message| RequestError::BadParam {
                port: name.clone(),
                message: message.to_string(),
            })?;
    }
    Ok(())
}

//! The runnable trees and their ports (`GET /v1/trees`), and the check a mission request
//! passes before anything moves: a plain tree name inside the tree directories, a tree
//! that loads, and parameters the main tree's ports accept.

use serde::Serialize;

use super::error::ApiError;
use crate::bt::Value;
use crate::mission::config::is_plain_tree_name;
use crate::mission::{Executive, MissionError, Params, RunOptions};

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

/// Every tree of the configured tree directories with its main tree's ports.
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

/// Checks a mission request: `422` for a name that is not plain, `404` for an unknown
/// tree, `422` for a tree that does not load or a parameter its port refuses.
pub fn check(
    executive: &Executive,
    tree: &str,
    main: Option<&str>,
    params: &Params,
) -> Result<(), ApiError> {
    if !is_plain_tree_name(tree) {
        return Err(ApiError::unprocessable(format!(
            "tree name '{}' must be a plain name (letters, digits, _ and -)",
            tree.escape_debug()
        )));
    }
    if !executive.tree_names().iter().any(|n| n == tree) {
        return Err(ApiError::not_found(format!("no tree '{tree}'")));
    }
    let (set, _, _) = match executive.prepare(tree, &Params::new(), &options(main)) {
        Ok(p) => p,
        Err(MissionError::Setup(e)) => return Err(ApiError::internal(e)),
        Err(e) => return Err(ApiError::unprocessable(e.to_string())),
    };
    for (name, value) in params {
        set.check_params(&set.main, &[(name.clone(), value.clone())])
            .map_err(|e| ApiError::bad_param(name, e))?;
    }
    Ok(())
}

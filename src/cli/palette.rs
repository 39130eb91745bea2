//! The node palette the CLI loads trees against: the built-in nodes plus the
//! skill manifests in `skills/`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context};

use crate::bt::manifest::load_manifests;
use crate::bt::Registry;

/// The `skills/` directory: the one given, else `./skills`, else the one
/// beside the tree file's directory (`trees/../skills`).
pub fn skills_dir(given: Option<&Path>, tree: Option<&Path>) -> Option<PathBuf> {
    if let Some(dir) = given {
        return Some(dir.to_path_buf());
    }
    let local = PathBuf::from("skills");
    if local.is_dir() {
        return Some(local);
    }
    let beside = tree?.parent()?.parent()?.join("skills");
    beside.is_dir().then_some(beside)
}

/// Built-ins plus every manifest of the skills directory. Kinds without a
/// registered Rust skill fail with `NoSkill` when ticked.
pub fn registry(skills: Option<&Path>, tree: Option<&Path>) -> anyhow::Result<Registry> {
    let mut registry = Registry::with_builtins();
    if let Some(dir) = skills_dir(skills, tree) {
        match load_manifests(&dir) {
            Ok(specs) => {
                for spec in specs {
                    if registry.contains(&spec.kind) {
                        bail!(
                            "{}: skill '{}' has the name of a built-in node",
                            dir.display(),
                            spec.kind
                        );
                    }
                    registry.register_declared(spec);
                }
            }
            Err(errors) => {
                let text: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
                return Err(anyhow::anyhow!(text.join("\n"))).context("invalid skill manifests");
            }
        }
    } else if skills.is_some() {
        bail!("skills directory not found");
    }
    Ok(registry)
}

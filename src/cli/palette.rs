//! The node palette the CLI loads trees against: the built-in nodes plus the
//! skill manifests in `skills/`.

use std::path::{Path, PathBuf};

use anyhow::bail;

use crate::bt::manifest::load_manifests;
use crate::bt::Registry;

/// The `skills/` directory: the one given, else `./skills`, else the one
/// beside the tree file's directory (`trees/../skills`), else the configuration's
/// (`jamb run`'s), else the built-in manifests.
pub fn skills_dir(given: Option<&Path>, tree: Option<&Path>) -> PathBuf {
    if let Some(dir) = given {
        return dir.to_path_buf();
    }
    let local = PathBuf::from("skills");
    if local.is_dir() {
        return local;
    }
    let beside = tree
        .and_then(|t| Some(t.parent()?.parent()?.join("skills")))
        .filter(|dir| crate::files::is_dir(dir));
    beside
        .or_else(|| {
            crate::mission::MissionConfig::find(None)
                .ok()
                .map(|c| c.skills)
        })
        .unwrap_or_else(|| crate::files::builtin("skills"))
}

/// A tree argument: a path when it looks like one (`trees/open_door.yaml`), else the
/// name of a tree in the configured tree directories (`open_door`).
pub fn tree_file(arg: &Path) -> anyhow::Result<PathBuf> {
    let looks_like_path = arg.extension().is_some() || arg.components().count() > 1;
    match arg.to_str() {
        Some(name) if !looks_like_path => {
            crate::mission::MissionConfig::find(None)?.tree_file(name)
        }
        _ => Ok(arg.to_path_buf()),
    }
}

/// Built-ins plus every manifest of the skills directory. Kinds without a
/// registered Rust skill fail with `NoSkill` when ticked.
pub fn registry(skills: Option<&Path>, tree: Option<&Path>) -> anyhow::Result<Registry> {
    let mut registry = Registry::with_builtins();
    let dir = skills_dir(skills, tree);
    let specs = load_manifests(&dir).map_err(|errors| {
        let text: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
        anyhow::anyhow!(text.join("\n")).context("invalid skill manifests")
    })?;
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
    Ok(registry)
}

/// Loads a tree argument ([`tree_file`]) against the palette of [`registry`]; load errors
/// are printed (`file:line:column: message`) and give `None`.
pub fn load_tree(
    arg: &Path,
    skills: Option<&Path>,
    main: Option<&str>,
) -> anyhow::Result<Option<crate::bt::TreeSet>> {
    let tree = tree_file(arg)?;
    let registry = registry(skills, Some(&tree))?;
    match crate::bt::TreeSet::load_file(&tree, &registry, main) {
        Ok(set) => Ok(Some(set)),
        Err(errors) => {
            eprintln!("{errors}");
            Ok(None)
        }
    }
}

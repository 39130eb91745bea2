//! The defaults compiled into the binary: configuration, worlds, trees, skill manifests,
//! the HSR's URDF and the door detector with its card. An installed `jamb` runs its main
//! job from any directory with these alone.

use std::borrow::Cow;

use rust_embed::Embed;

#[derive(Embed)]
#[folder = "config/"]
#[include = "*.yaml"]
#[include = "worlds/*.yaml"]
struct Config;

#[derive(Embed)]
#[folder = "trees/"]
#[include = "*.yaml"]
#[include = "**/*.yaml"]
struct Trees;

#[derive(Embed)]
#[folder = "skills/"]
#[include = "*.yaml"]
struct Skills;

#[derive(Embed)]
#[folder = "urdf/"]
#[include = "*.urdf"]
struct Urdf;

#[derive(Embed)]
#[folder = "models/"]
#[include = "door_detector.*"]
struct Models;

/// A bundled file by its path relative to the bundle's root (`trees/open_door.yaml`).
pub fn get(relative: &str) -> Option<Cow<'static, [u8]>> {
    let (folder, rest) = relative.split_once('/')?;
    let file = match folder {
        "config" => Config::get(rest),
        "trees" => Trees::get(rest),
        "skills" => Skills::get(rest),
        "urdf" => Urdf::get(rest),
        "models" => Models::get(rest),
        _ => None,
    }?;
    Some(file.data)
}

/// Every bundled file's path relative to the bundle's root, sorted.
pub fn all() -> Vec<String> {
    let mut paths: Vec<String> = Config::iter()
        .map(|p| format!("config/{p}"))
        .chain(Trees::iter().map(|p| format!("trees/{p}")))
        .chain(Skills::iter().map(|p| format!("skills/{p}")))
        .chain(Urdf::iter().map(|p| format!("urdf/{p}")))
        .chain(Models::iter().map(|p| format!("models/{p}")))
        .collect();
    paths.sort();
    paths
}

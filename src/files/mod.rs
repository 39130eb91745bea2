//! Reading the files a run needs from disk or from the defaults built into the binary.
//!
//! A path under [`BUILTIN_ROOT`] (`builtin:/trees/open_door.yaml`) names a bundled file;
//! every other path is a file on disk. Paths join and take parents as usual, so relative
//! paths in a bundled configuration or tree resolve inside the bundle. Whoever loads a
//! tree, a configuration, a world, a URDF, manifests or a model reads through here.

mod builtin;

use std::borrow::Cow;
use std::io;
use std::path::{Component, Path, PathBuf};

/// The root of the bundled defaults, as a path prefix.
pub const BUILTIN_ROOT: &str = "builtin:";

/// A path inside the bundle: `builtin("config/default.yaml")`.
pub fn builtin(relative: &str) -> PathBuf {
    Path::new(BUILTIN_ROOT).join(relative)
}

/// The path relative to the bundle's root when `path` names a bundled file (`..` and `.`
/// resolved), `None` for a path on disk.
pub fn builtin_relative(path: &Path) -> Option<String> {
    let mut components = path.components();
    match components.next() {
        Some(Component::Normal(first)) if first == BUILTIN_ROOT => {}
        _ => return None,
    }
    let mut parts: Vec<String> = Vec::new();
    for c in components {
        match c {
            Component::Normal(part) => parts.push(part.to_string_lossy().into_owned()),
            Component::ParentDir => {
                parts.pop();
            }
            Component::CurDir | Component::RootDir | Component::Prefix(_) => {}
        }
    }
    Some(parts.join("/"))
}

/// A bundled path with `.` and `..` resolved (`builtin:/config/../trees` is
/// `builtin:/trees`); a path on disk unchanged.
pub fn tidy(path: PathBuf) -> PathBuf {
    match builtin_relative(&path) {
        Some(relative) => builtin(&relative),
        None => path,
    }
}

/// True when `path` names a bundled file or directory rather than one on disk.
pub fn is_builtin(path: &Path) -> bool {
    builtin_relative(path).is_some()
}

fn not_bundled(path: &Path) -> io::Error {
    io::Error::new(
        io::ErrorKind::NotFound,
        format!("{} is not among the built-in files", path.display()),
    )
}

/// The bytes of a file on disk or in the bundle.
pub fn read(path: &Path) -> io::Result<Cow<'static, [u8]>> {
    match builtin_relative(path) {
        Some(relative) => builtin::get(&relative).ok_or_else(|| not_bundled(path)),
        None => std::fs::read(path).map(Cow::Owned),
    }
}

/// The text of a file on disk or in the bundle.
pub fn read_to_string(path: &Path) -> io::Result<String> {
    match builtin_relative(path) {
        Some(_) => String::from_utf8(read(path)?.into_owned())
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e)),
        None => std::fs::read_to_string(path),
    }
}

/// True for an existing file, on disk or in the bundle.
pub fn is_file(path: &Path) -> bool {
    match builtin_relative(path) {
        Some(relative) => builtin::get(&relative).is_some(),
        None => path.is_file(),
    }
}

/// True for an existing directory, on disk or in the bundle.
pub fn is_dir(path: &Path) -> bool {
    match builtin_relative(path) {
        Some(relative) if relative.is_empty() => true,
        Some(relative) => {
            let prefix = format!("{relative}/");
            builtin::all().iter().any(|p| p.starts_with(&prefix))
        }
        None => path.is_dir(),
    }
}

/// The files directly inside a directory (not its subdirectories), sorted.
pub fn list_files(dir: &Path) -> io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = match builtin_relative(dir) {
        Some(relative) => {
            if !is_dir(dir) {
                return Err(not_bundled(dir));
            }
            let prefix = if relative.is_empty() {
                String::new()
            } else {
                format!("{relative}/")
            };
            builtin::all()
                .into_iter()
                .filter_map(|p| p.strip_prefix(&prefix).map(str::to_string))
                .filter(|rest| !rest.contains('/'))
                .map(|name| dir.join(name))
                .collect()
        }
        None => std::fs::read_dir(dir)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file())
            .collect(),
    };
    files.sort();
    Ok(files)
}

/// Writes the bundle under `dir` as a checkout has it (`config/`, `trees/`, `skills/`,
/// `urdf/`, `models/`), refusing to replace a file unless `overwrite`. Returns the files
/// written.
pub fn write_builtin_copy(dir: &Path, overwrite: bool) -> io::Result<Vec<PathBuf>> {
    let files = builtin::all();
    let targets: Vec<PathBuf> = files.iter().map(|f| dir.join(f)).collect();
    if !overwrite {
        if let Some(existing) = targets.iter().find(|t| t.exists()) {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!(
                    "{} exists (pass --force to replace the defaults' files)",
                    existing.display()
                ),
            ));
        }
    }
    for (file, target) in files.iter().zip(&targets) {
        let data = builtin::get(file).ok_or_else(|| not_bundled(Path::new(file)))?;
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(target, &data)?;
    }
    Ok(targets)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_paths_resolve_parents_inside_the_bundle() {
        let config = builtin("config/default.yaml");
        assert_eq!(
            builtin_relative(&config).as_deref(),
            Some("config/default.yaml")
        );
        let urdf = config.parent().unwrap().join("../urdf/hsrb.urdf");
        assert_eq!(builtin_relative(&urdf).as_deref(), Some("urdf/hsrb.urdf"));
        assert!(is_file(&urdf));
        assert_eq!(tidy(urdf), builtin("urdf/hsrb.urdf"));
        assert_eq!(tidy(PathBuf::from("a/../b")), PathBuf::from("a/../b"));
        assert_eq!(builtin_relative(Path::new("config/default.yaml")), None);
        assert_eq!(builtin_relative(Path::new("/builtin:/x")), None);
    }

    #[test]
    fn the_bundle_holds_what_a_run_needs_and_matches_the_checkout() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for needed in [
            "config/default.yaml",
            "config/learning.yaml",
            "config/hsr_ros2.yaml",
            "config/worlds/default.yaml",
            "trees/open_door.yaml",
            "trees/lib/idioms.yaml",
            "skills/Unlatch.yaml",
            "urdf/hsrb.urdf",
            "models/door_detector.onnx",
            "models/door_detector.card.yaml",
        ] {
            let bundled = read(&builtin(needed)).unwrap_or_else(|e| panic!("{needed}: {e}"));
            let on_disk = std::fs::read(root.join(needed)).unwrap();
            assert!(bundled.as_ref() == on_disk.as_slice(), "{needed} differs");
        }
        assert!(!builtin::all().iter().any(|f| f.starts_with("models/tools")));
    }

    #[test]
    fn bundled_directories_list_their_own_files_only() {
        let trees = list_files(&builtin("trees")).unwrap();
        assert!(trees.contains(&builtin("trees/open_door.yaml")));
        assert!(!trees.iter().any(|t| t.starts_with(builtin("trees/lib"))));
        assert!(is_dir(&builtin("trees/lib")));
        assert!(!is_dir(&builtin("nowhere")));
        assert!(list_files(&builtin("nowhere")).is_err());
        let err = read_to_string(&builtin("trees/none.yaml")).unwrap_err();
        assert!(
            err.to_string().contains("builtin:/trees/none.yaml"),
            "{err}"
        );
    }

    #[test]
    fn a_copy_refuses_to_replace_files_unless_asked() {
        let dir = std::env::temp_dir().join(format!("jamb-files-copy-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let written = write_builtin_copy(&dir, false).unwrap();
        assert!(written.contains(&dir.join("trees/open_door.yaml")));
        assert!(write_builtin_copy(&dir, false).is_err());
        assert!(write_builtin_copy(&dir, true).is_ok());
        let _ = std::fs::remove_dir_all(&dir);
    }
}

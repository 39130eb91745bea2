//! `config/default.yaml`: which backend, world, robot model, detector, data directory and
//! tree directories a mission uses. Relative paths are relative to the config file.

use std::path::{Path, PathBuf};

use serde::Deserialize;

/// Which door detector the skills use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DetectorChoice {
    /// The ONNX model when its file exists, else the geometric detector.
    Auto,
    /// The ONNX model; an error when it is missing.
    Onnx,
    /// The model-free geometric detector.
    Geometric,
}

/// The robot backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BackendChoice {
    /// The built-in door world.
    Sim,
    /// The HSR over ROS 2 (`jamb serve`); names and timeouts in the `ros2` file.
    Ros2,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigFile {
    #[serde(default)]
    backend: Option<BackendChoice>,
    #[serde(default)]
    world: Option<PathBuf>,
    #[serde(default)]
    urdf: Option<PathBuf>,
    #[serde(default)]
    detector: Option<DetectorChoice>,
    #[serde(default)]
    model: Option<PathBuf>,
    #[serde(default)]
    data_dir: Option<PathBuf>,
    #[serde(default)]
    trees: Option<Vec<PathBuf>>,
    #[serde(default)]
    skills: Option<PathBuf>,
    #[serde(default)]
    learning: Option<PathBuf>,
    #[serde(default)]
    ros2: Option<PathBuf>,
}

/// A resolved mission configuration (all paths absolute or relative to the working
/// directory).
#[derive(Debug, Clone, PartialEq)]
pub struct MissionConfig {
    pub backend: BackendChoice,
    /// The sim world file; `None` is the built-in default home.
    pub world: Option<PathBuf>,
    pub urdf: PathBuf,
    pub detector: DetectorChoice,
    pub model: PathBuf,
    /// The semantic map's directory; `None` runs without a map.
    pub data_dir: Option<PathBuf>,
    pub trees: Vec<PathBuf>,
    pub skills: PathBuf,
    /// Learning settings file, if any.
    pub learning: Option<PathBuf>,
    /// The ROS 2 backend's names and timeouts (`config/hsr_ros2.yaml`).
    pub ros2: PathBuf,
}

impl MissionConfig {
    /// Defaults relative to a project root (`config/`, `urdf/`, `models/`, ...).
    pub fn defaults_in(root: &Path) -> Self {
        MissionConfig {
            backend: BackendChoice::Sim,
            world: None,
            urdf: root.join("urdf/hsrb.urdf"),
            detector: DetectorChoice::Auto,
            model: root.join("models/door_detector.onnx"),
            data_dir: Some(root.join("data")),
            trees: vec![root.join("trees")],
            skills: root.join("skills"),
            learning: None,
            ros2: root.join("config/hsr_ros2.yaml"),
        }
    }

    /// Reads a config file. `JAMB_DATA_DIR` overrides `data_dir`.
    pub fn load(path: impl AsRef<Path>) -> anyhow::Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let file: ConfigFile = serde_saphyr::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let dir = path.parent().unwrap_or(Path::new("."));
        let root = dir.parent().unwrap_or(Path::new("."));
        let at = |p: PathBuf| if p.is_absolute() { p } else { dir.join(p) };
        let d = Self::defaults_in(root);
        let mut config = MissionConfig {
            backend: file.backend.unwrap_or(d.backend),
            world: file.world.map(at),
            urdf: file.urdf.map(at).unwrap_or(d.urdf),
            detector: file.detector.unwrap_or(d.detector),
            model: file.model.map(at).unwrap_or(d.model),
            data_dir: file.data_dir.map(at).or(d.data_dir),
            trees: file
                .trees
                .map(|t| t.into_iter().map(at).collect())
                .unwrap_or(d.trees),
            skills: file.skills.map(at).unwrap_or(d.skills),
            learning: file.learning.map(at),
            ros2: file.ros2.map(at).unwrap_or(d.ros2),
        };
        if let Some(dir) = std::env::var_os("JAMB_DATA_DIR") {
            config.data_dir = Some(PathBuf::from(dir));
        }
        Ok(config)
    }

    /// The tree file a name stands for: `NAME.yaml` in the first tree directory that has
    /// it. Names are plain identifiers, never paths.
    pub fn tree_file(&self, name: &str) -> anyhow::Result<PathBuf> {
        let plain = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !plain {
            anyhow::bail!("tree name '{name}' must be a plain name (letters, digits, _ and -)");
        }
        for dir in &self.trees {
            let file = dir.join(format!("{name}.yaml"));
            if file.is_file() {
                return Ok(file);
            }
        }
        anyhow::bail!(
            "no tree '{name}' in {}",
            self.trees
                .iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }

    /// Every runnable tree: the names of the `.yaml` files in the tree directories.
    pub fn tree_names(&self) -> Vec<String> {
        let mut names = Vec::new();
        for dir in &self.trees {
            let Ok(entries) = std::fs::read_dir(dir) else {
                continue;
            };
            for entry in entries.flatten() {
                let path = entry.path();
                if path.extension().is_some_and(|e| e == "yaml") && path.is_file() {
                    if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
                        if !names.iter().any(|n| n == stem) {
                            names.push(stem.to_string());
                        }
                    }
                }
            }
        }
        names.sort();
        names
    }
}

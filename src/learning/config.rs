//! Deployment settings of learning and the semantic map, read from
//! `config/learning.yaml` (every field optional; defaults as in that file).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::demonstrations::DemonstrationParams;
use super::params::FitParams;

/// The default settings file, relative to the working directory.
pub const DEFAULT_CONFIG: &str = "config/learning.yaml";

/// Settings of `config/learning.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LearningConfig {
    /// Directory of the semantic map database (`semantic_map.sqlite`).
    pub data_dir: PathBuf,
    pub fit: FitParams,
    pub demonstration: DemonstrationParams,
}

impl Default for LearningConfig {
    fn default() -> Self {
        LearningConfig {
            data_dir: PathBuf::from("data"),
            fit: FitParams::default(),
            demonstration: DemonstrationParams::default(),
        }
    }
}

impl LearningConfig {
    /// Reads a settings file.
    pub fn load(path: &Path) -> anyhow::Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let config: LearningConfig = serde_saphyr::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        config.fit.validate()?;
        Ok(config)
    }

    /// Reads `path` if given, else [`DEFAULT_CONFIG`] if it exists, else defaults.
    /// `JAMB_DATA_DIR`, when set, overrides `data_dir`.
    pub fn resolve(path: Option<&Path>) -> anyhow::Result<Self> {
        let mut config = match path {
            Some(p) => Self::load(p)?,
            None if Path::new(DEFAULT_CONFIG).exists() => Self::load(Path::new(DEFAULT_CONFIG))?,
            None => Self::default(),
        };
        if let Some(dir) = std::env::var_os("JAMB_DATA_DIR") {
            config.data_dir = PathBuf::from(dir);
        }
        Ok(config)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_config_matches_the_defaults() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_CONFIG);
        let loaded = LearningConfig::load(&path).unwrap();
        assert_eq!(loaded, LearningConfig::default());
    }
}

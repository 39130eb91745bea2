//! Deployment settings of learning and the semantic map, read from
//! `config/learning.yaml` (every field optional; defaults as in that file).

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::demonstrations::DemonstrationParams;
use super::params::FitParams;

/// The default settings file, relative to the working directory.
pub const DEFAULT_CONFIG: &str = "config/learning.yaml";

/// What the mission's learner is given of the handle's motion.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum LearnFrom {
    /// Handle positions only (the default: in the mission, the orientation read through the
    /// compliant wrist still misleads the opening steps; see docs/learning.md).
    #[default]
    Positions,
    /// Positions and the handle's measured orientation while one grasp holds: a hinged door
    /// turns the hand, which decides short arcs that positions alone cannot.
    Poses,
    /// The poses decide the model's kind only; its parameters come from the positions. The
    /// orientation tells a turning handle from a sliding one even on a short arc, but it is
    /// read through the compliant wrist, so any bias in it would move the hinge the steps
    /// follow; here the positions place the hinge as with `positions`
    /// (docs/learning.md: fewer recoveries than `poses` on the default doors, worse on short
    /// openings; not the default).
    #[serde(rename = "poses-kind")]
    PosesKind,
}

/// Settings of `config/learning.yaml`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LearningConfig {
    pub fit: FitParams,
    pub demonstration: DemonstrationParams,
}

impl LearningConfig {
    /// Reads a settings file.
    pub fn load(path: &Path) -> anyhow::Result<Self> {
        let text = crate::files::read_to_string(path)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        let config: LearningConfig = serde_saphyr::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        config.fit.validate()?;
        Ok(config)
    }

    /// Reads `path` if given, else [`DEFAULT_CONFIG`] if it exists, else the built-in one.
    pub fn resolve(path: Option<&Path>) -> anyhow::Result<Self> {
        match path {
            Some(p) => Self::load(p),
            None if Path::new(DEFAULT_CONFIG).exists() => Self::load(Path::new(DEFAULT_CONFIG)),
            None => Self::load(&crate::files::builtin(DEFAULT_CONFIG)),
        }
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

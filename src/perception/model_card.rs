//! The model card that travels beside an ONNX model (`<model>.card.yaml`): class names in
//! output order, the input size, and the default thresholds. Other fields (architecture,
//! training data, measured mAP, speed) are for people and are ignored here.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::error::{PerceptionError, Result};
use super::second_look::SecondLookParams;

/// The machine-read part of a model card.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ModelCard {
    /// Class names, in the order of the model's class scores.
    pub classes: Vec<String>,
    /// Network input `[width, height]`; when absent, taken from the model's input shape.
    #[serde(default)]
    pub input_size: Option<[usize; 2]>,
    /// Minimum class score of a kept detection.
    #[serde(default = "default_score_threshold")]
    pub score_threshold: f64,
    /// IoU above which a lower-scored box of the same class is suppressed.
    #[serde(default = "default_iou_threshold")]
    pub iou_threshold: f64,
    /// A second look at each detected door for its handles (see
    /// [`super::second_look`]); absent, the detector looks once.
    #[serde(default)]
    pub second_look: Option<SecondLookParams>,
}

fn default_score_threshold() -> f64 {
    0.25
}

fn default_iou_threshold() -> f64 {
    0.45
}

impl ModelCard {
    /// Where the card of `model` lives: the same path with `.onnx` replaced by `.card.yaml`.
    pub fn path_for(model: &Path) -> PathBuf {
        model.with_extension("card.yaml")
    }

    /// Parses a card.
    pub fn parse(text: &str, name: &str) -> Result<Self> {
        let card: Self = serde_saphyr::from_str(text).map_err(|e| PerceptionError::Parse {
            path: name.to_string(),
            line: 0,
            reason: e.to_string(),
        })?;
        if card.classes.is_empty() {
            return Err(PerceptionError::Parse {
                path: name.to_string(),
                line: 0,
                reason: "`classes` is empty".into(),
            });
        }
        Ok(card)
    }

    /// Reads the card beside `model`.
    pub fn for_model(model: &Path) -> Result<Self> {
        let path = Self::path_for(model);
        let text = crate::files::read_to_string(&path).map_err(|source| PerceptionError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::parse(&text, &path.display().to_string())
    }
}

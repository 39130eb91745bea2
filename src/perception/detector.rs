//! The door/handle detector: an ONNX YOLO model run with tract (pure Rust, no native runtime).
//! One call does letterbox → inference → decode → per-class NMS and returns boxes in the
//! original image's pixels. Class names and thresholds come from the model card beside the
//! model file.

use std::path::Path;
use std::sync::Arc;

use image::RgbImage;
use tract_onnx::prelude::*;

use super::detection::Detection;
use super::error::{PerceptionError, Result};
use super::letterbox::letterbox_into;
use super::model_card::ModelCard;
use super::nms::non_max_suppression;
use super::yolo_decode::decode_yolo;

/// Most detections returned per image.
pub const MAX_DETECTIONS: usize = 300;

/// Network input size used when neither the card nor the model fixes it.
pub const DEFAULT_INPUT_SIZE: usize = 640;

/// A loaded detector.
pub struct Detector {
    plan: Arc<TypedRunnableModel>,
    card: ModelCard,
    input_w: u32,
    input_h: u32,
    /// Minimum score of a returned detection (from the card unless changed).
    pub score_threshold: f64,
    /// NMS IoU threshold (from the card unless changed).
    pub iou_threshold: f64,
}

fn tract_err(e: impl std::fmt::Display) -> PerceptionError {
    PerceptionError::Detector(e.to_string())
}

impl Detector {
    /// Loads `model` and the card beside it ([`ModelCard::path_for`]).
    pub fn load(model: &Path) -> Result<Self> {
        let card = ModelCard::for_model(model)?;
        Self::load_with_card(model, card)
    }

    /// Loads `model` with an explicit card.
    pub fn load_with_card(model: &Path, card: ModelCard) -> Result<Self> {
        let name = model.display().to_string();
        // A model on disk loads by path, so tensors kept in files beside it are found.
        let inference = if crate::files::is_builtin(model) {
            let bytes = crate::files::read(model).map_err(|source| PerceptionError::Io {
                path: name.clone(),
                source,
            })?;
            tract_onnx::onnx().model_for_read(&mut bytes.as_ref())
        } else {
            tract_onnx::onnx().model_for_path(model)
        }
        .map_err(|e| PerceptionError::Detector(format!("{name}: {e:#}")))?;
        let declared = inference
            .input_fact(0)
            .ok()
            .and_then(|f| f.shape.as_concrete_finite().ok().flatten())
            .filter(|s| s.len() == 4)
            .map(|s| [s[3], s[2]]);
        let [w, h] = card
            .input_size
            .or(declared)
            .unwrap_or([DEFAULT_INPUT_SIZE, DEFAULT_INPUT_SIZE]);
        if w == 0 || h == 0 {
            return Err(PerceptionError::Detector(format!(
                "{name}: input size {w}x{h}"
            )));
        }
        let plan = inference
            .with_input_fact(
                0,
                InferenceFact::dt_shape(f32::datum_type(), tvec!(1, 3, h, w)),
            )
            .and_then(|m| m.into_optimized())
            .and_then(|m| m.into_runnable())
            .map_err(|e| PerceptionError::Detector(format!("{name}: {e:#}")))?;
        Ok(Self {
            plan,
            score_threshold: card.score_threshold,
            iou_threshold: card.iou_threshold,
            card,
            input_w: w as u32,
            input_h: h as u32,
        })
    }

    /// Class names in output order.
    pub fn classes(&self) -> &[String] {
        &self.card.classes
    }

    /// Network input `(width, height)`.
    pub fn input_size(&self) -> (u32, u32) {
        (self.input_w, self.input_h)
    }

    /// Detects objects in `image`; boxes are in its pixels, highest score first.
    pub fn detect(&self, image: &RgbImage) -> Result<Vec<Detection>> {
        if image.width() == 0 || image.height() == 0 {
            return Err(PerceptionError::Detector("empty image".into()));
        }
        let mut data = Vec::new();
        let lb = letterbox_into(image, self.input_w, self.input_h, &mut data);
        let shape = [1, 3, self.input_h as usize, self.input_w as usize];
        let input = Tensor::from_shape(&shape, &data).map_err(tract_err)?;
        let outputs = self.plan.run(tvec!(input.into())).map_err(tract_err)?;
        let output = outputs
            .first()
            .ok_or_else(|| PerceptionError::Detector("the model has no output".into()))?;
        let view = output.to_plain_array_view::<f32>().map_err(tract_err)?;
        let out_shape = view.shape().to_vec();
        let values: Vec<f32> = view.iter().copied().collect();
        let candidates = decode_yolo(
            &values,
            &out_shape,
            &self.card.classes,
            &lb,
            self.score_threshold,
            image.width() as f64,
            image.height() as f64,
        )?;
        Ok(non_max_suppression(
            candidates,
            self.iou_threshold,
            MAX_DETECTIONS,
        ))
    }
}

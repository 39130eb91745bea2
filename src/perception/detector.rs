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
use super::second_look::{crops_to_look_at, look_again, SecondLookParams};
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
    /// The second look at doors for handles (from the card unless changed; `None` looks once).
    pub second_look: Option<SecondLookParams>,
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
            second_look: card.second_look,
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

    /// Runs the network alone on a letterboxed, normalised `[1, 3, h, w]` input (what
    /// [`letterbox_into`] writes): the raw output values and their shape. Public so the
    /// benchmark can time inference apart from letterboxing, decoding and NMS.
    pub fn infer(&self, input: &[f32]) -> Result<(Vec<f32>, Vec<usize>)> {
        let shape = [1, 3, self.input_h as usize, self.input_w as usize];
        let input = Tensor::from_shape(&shape, input).map_err(tract_err)?;
        let outputs = self.plan.run(tvec!(input.into())).map_err(tract_err)?;
        let output = outputs
            .first()
            .ok_or_else(|| PerceptionError::Detector("the model has no output".into()))?;
        let view = output.to_plain_array_view::<f32>().map_err(tract_err)?;
        Ok((view.iter().copied().collect(), view.shape().to_vec()))
    }

    /// Time spent in each kind of operator of the optimised plan over `runs` inferences on
    /// `input`, most expensive first: `(operator name, total time, nodes of that kind)`. For
    /// finding where tract's time goes (`cargo bench --bench perception -- detector`).
    pub fn profile_inference(
        &self,
        input: &[f32],
        runs: usize,
    ) -> Result<Vec<(String, std::time::Duration, usize)>> {
        use std::collections::HashMap;
        use std::time::{Duration, Instant};
        let shape = [1, 3, self.input_h as usize, self.input_w as usize];
        let tensor = Tensor::from_shape(&shape, input).map_err(tract_err)?;
        let mut state = self.plan.spawn().map_err(tract_err)?;
        let mut per_op: HashMap<String, (Duration, std::collections::HashSet<usize>)> =
            HashMap::new();
        for _ in 0..runs {
            state
                .run_plan_with_eval(
                    tvec!(tensor.clone().into()),
                    |ctx, op_state, node, inputs| {
                        let t0 = Instant::now();
                        let out = tract_onnx::tract_core::plan::eval(ctx, op_state, node, inputs);
                        let entry = per_op.entry(node.op().name().to_string()).or_default();
                        entry.0 += t0.elapsed();
                        entry.1.insert(node.id);
                        out
                    },
                )
                .map_err(tract_err)?;
        }
        let mut rows: Vec<_> = per_op
            .into_iter()
            .map(|(name, (time, nodes))| (name, time / runs.max(1) as u32, nodes.len()))
            .collect();
        rows.sort_by_key(|row| std::cmp::Reverse(row.1));
        Ok(rows)
    }

    /// Detects objects in `image`; boxes are in its pixels, highest score first. With a
    /// second look configured, the doors found are looked at again for their handles.
    pub fn detect(&self, image: &RgbImage) -> Result<Vec<Detection>> {
        let first = self.detect_once(image)?;
        let Some(params) = &self.second_look else {
            return Ok(first);
        };
        let crops = crops_to_look_at(
            &first,
            (image.width(), image.height()),
            self.input_size(),
            params,
        );
        look_again(
            image,
            first,
            &crops,
            self.iou_threshold,
            MAX_DETECTIONS,
            |crop| self.detect_once(crop),
        )
    }

    /// One look: letterbox, inference, decode, NMS.
    pub fn detect_once(&self, image: &RgbImage) -> Result<Vec<Detection>> {
        if image.width() == 0 || image.height() == 0 {
            return Err(PerceptionError::Detector("empty image".into()));
        }
        let mut data = Vec::new();
        let lb = letterbox_into(image, self.input_w, self.input_h, &mut data);
        let (values, out_shape) = self.infer(&data)?;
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

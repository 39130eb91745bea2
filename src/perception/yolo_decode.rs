//! Decoding the raw output of a YOLOv8 / YOLO11 ONNX export: a `[1, 4 + C, A]` tensor whose
//! first four rows are the box centre and size `(cx, cy, w, h)` in network-input pixels and
//! whose next `C` rows are per-class scores (already sigmoid), one column per anchor.
//! The transposed layout `[1, A, 4 + C]` is accepted too.

use super::detection::{BoundingBox, Detection};
use super::error::{PerceptionError, Result};
use super::letterbox::Letterbox;

/// Which axis of the output holds the anchors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputLayout {
    /// `[1, 4 + C, A]` (what Ultralytics exports).
    ChannelsFirst,
    /// `[1, A, 4 + C]`.
    AnchorsFirst,
}

/// Works out the layout from the output shape and the class count.
pub fn output_layout(shape: &[usize], classes: usize) -> Result<(OutputLayout, usize)> {
    let rows = 4 + classes;
    match shape {
        [1, r, a] if *r == rows => Ok((OutputLayout::ChannelsFirst, *a)),
        [1, a, r] if *r == rows => Ok((OutputLayout::AnchorsFirst, *a)),
        _ => Err(PerceptionError::Detector(format!(
            "output shape {shape:?} is not [1, 4 + {classes}, anchors] (the model card lists {classes} classes)"
        ))),
    }
}

/// Candidate detections (before NMS) with score ≥ `score_threshold`: for each anchor its best
/// class, the box mapped back through the letterbox and clipped to the `width × height` image.
pub fn decode_yolo(
    output: &[f32],
    shape: &[usize],
    classes: &[String],
    letterbox: &Letterbox,
    score_threshold: f64,
    width: f64,
    height: f64,
) -> Result<Vec<Detection>> {
    let (layout, anchors) = output_layout(shape, classes.len())?;
    let rows = 4 + classes.len();
    if output.len() != rows * anchors {
        return Err(PerceptionError::Detector(format!(
            "output has {} values, shape {shape:?} needs {}",
            output.len(),
            rows * anchors
        )));
    }
    let at = |row: usize, anchor: usize| match layout {
        OutputLayout::ChannelsFirst => output[row * anchors + anchor],
        OutputLayout::AnchorsFirst => output[anchor * rows + row],
    };
    let mut out = Vec::new();
    for a in 0..anchors {
        let (mut best, mut best_score) = (0, f32::NEG_INFINITY);
        for c in 0..classes.len() {
            let s = at(4 + c, a);
            if s > best_score {
                best = c;
                best_score = s;
            }
        }
        let score = best_score as f64;
        if score.is_nan() || score < score_threshold {
            continue;
        }
        let (cx, cy, w, h) = (
            at(0, a) as f64,
            at(1, a) as f64,
            at(2, a) as f64,
            at(3, a) as f64,
        );
        if !(cx.is_finite()
            && cy.is_finite()
            && w > 0.0
            && h > 0.0
            && w.is_finite()
            && h.is_finite())
        {
            continue;
        }
        let (x1, y1) = letterbox.to_original(cx - w / 2.0, cy - h / 2.0);
        let (x2, y2) = letterbox.to_original(cx + w / 2.0, cy + h / 2.0);
        let bbox = BoundingBox { x1, y1, x2, y2 }.clipped(width, height);
        if bbox.area() <= 0.0 {
            continue;
        }
        out.push(Detection {
            class_id: best,
            class: classes[best].clone(),
            score,
            bbox,
        });
    }
    Ok(out)
}

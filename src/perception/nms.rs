//! Per-class greedy non-maximum suppression: boxes are visited by decreasing score, and a box
//! is dropped when its IoU with an already kept box of the same class exceeds the threshold.

use super::detection::Detection;

/// Keeps the non-suppressed detections, highest score first, at most `max_keep` of them.
pub fn non_max_suppression(
    mut detections: Vec<Detection>,
    iou_threshold: f64,
    max_keep: usize,
) -> Vec<Detection> {
    detections.sort_by(|a, b| b.score.total_cmp(&a.score));
    let mut kept: Vec<Detection> = Vec::new();
    for d in detections {
        if kept.len() >= max_keep {
            break;
        }
        let suppressed = kept
            .iter()
            .any(|k| k.class_id == d.class_id && k.bbox.iou(&d.bbox) > iou_threshold);
        if !suppressed {
            kept.push(d);
        }
    }
    kept
}

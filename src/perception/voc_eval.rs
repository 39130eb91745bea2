//! Detector accuracy as PASCAL VOC 2012 measures it (thesis 4.1.6).
//!
//! Per class, all detections of the test set are sorted by decreasing score. Each is matched
//! to the ground-truth box of its image and class with the highest IoU; it is a true positive
//! when that IoU is > 0.5 and the box was not matched before, otherwise a false positive.
//! Accumulating gives the precision–recall curve `P = TP/(TP+FP)`, `R = TP/(TP+FN)`. The
//! precision is made monotone, `P(r) = max_{r' ≥ r} P(r')`, and AP is the area under that
//! piecewise-constant curve, `AP = Σ_i (r_{i+1} − r_i) · P(r_{i+1})`. mAP is the mean AP over
//! the classes that have ground truth.

use serde::Serialize;

use super::detection::Detection;

/// The VOC IoU threshold for a true positive (strictly greater).
pub const VOC_IOU_THRESHOLD: f64 = 0.5;

/// One image's detections and ground truth.
#[derive(Debug, Clone, Default)]
pub struct EvalImage {
    /// What the detector found.
    pub detections: Vec<Detection>,
    /// The labelled boxes.
    pub ground_truth: Vec<Detection>,
}

/// AP of one class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassAp {
    /// Class name.
    pub class: String,
    /// Average precision in `[0, 1]`; `None` when the class has no ground truth.
    pub ap: Option<f64>,
    /// Ground-truth boxes.
    pub ground_truth: usize,
    /// Detections.
    pub detections: usize,
    /// True positives.
    pub true_positives: usize,
}

/// Per-class AP and mAP.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VocReport {
    /// One entry per class, in class order.
    pub per_class: Vec<ClassAp>,
    /// Mean AP over the classes with ground truth (`None` if none has).
    pub map: Option<f64>,
}

/// VOC 2012 AP from a precision–recall curve ordered by increasing recall: pad with
/// `(0, 0)` and `(1, 0)`, make precision monotone from the right, and sum
/// `(r_{i+1} − r_i) · p_{i+1}` where recall changes.
pub fn voc_ap(recall: &[f64], precision: &[f64]) -> f64 {
    let mut mrec = Vec::with_capacity(recall.len() + 2);
    let mut mpre = Vec::with_capacity(precision.len() + 2);
    mrec.push(0.0);
    mpre.push(0.0);
    mrec.extend_from_slice(recall);
    mpre.extend_from_slice(precision);
    mrec.push(1.0);
    mpre.push(0.0);
    for i in (0..mpre.len() - 1).rev() {
        mpre[i] = mpre[i].max(mpre[i + 1]);
    }
    (0..mrec.len() - 1)
        .filter(|&i| mrec[i + 1] != mrec[i])
        .map(|i| (mrec[i + 1] - mrec[i]) * mpre[i + 1])
        .sum()
}

/// Evaluates detections against ground truth for `n_classes` classes (matched by
/// `class_id`), naming them with `classes`.
pub fn evaluate_voc(images: &[EvalImage], classes: &[String]) -> VocReport {
    let per_class: Vec<ClassAp> = classes
        .iter()
        .enumerate()
        .map(|(c, name)| class_ap(images, c, name))
        .collect();
    let with_gt: Vec<f64> = per_class.iter().filter_map(|c| c.ap).collect();
    let map = (!with_gt.is_empty()).then(|| with_gt.iter().sum::<f64>() / with_gt.len() as f64);
    VocReport { per_class, map }
}

fn class_ap(images: &[EvalImage], class_id: usize, name: &str) -> ClassAp {
    let n_gt: usize = images
        .iter()
        .map(|im| {
            im.ground_truth
                .iter()
                .filter(|g| g.class_id == class_id)
                .count()
        })
        .sum();
    // (score, image, detection) for this class over the whole set, most confident first.
    let mut dets: Vec<(f64, usize, usize)> = images
        .iter()
        .enumerate()
        .flat_map(|(i, im)| {
            im.detections
                .iter()
                .enumerate()
                .filter(|(_, d)| d.class_id == class_id)
                .map(move |(j, d)| (d.score, i, j))
        })
        .collect();
    dets.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut matched: Vec<Vec<bool>> = images
        .iter()
        .map(|im| vec![false; im.ground_truth.len()])
        .collect();
    let (mut tp, mut fp) = (0usize, 0usize);
    let mut recall = Vec::with_capacity(dets.len());
    let mut precision = Vec::with_capacity(dets.len());
    for &(_, i, j) in &dets {
        let det = &images[i].detections[j];
        let best = images[i]
            .ground_truth
            .iter()
            .enumerate()
            .filter(|(_, g)| g.class_id == class_id)
            .map(|(k, g)| (k, g.bbox.iou(&det.bbox)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match best {
            Some((k, iou)) if iou > VOC_IOU_THRESHOLD && !matched[i][k] => {
                matched[i][k] = true;
                tp += 1;
            }
            _ => fp += 1,
        }
        recall.push(if n_gt > 0 {
            tp as f64 / n_gt as f64
        } else {
            0.0
        });
        precision.push(tp as f64 / (tp + fp) as f64);
    }
    ClassAp {
        class: name.to_string(),
        ap: (n_gt > 0).then(|| voc_ap(&recall, &precision)),
        ground_truth: n_gt,
        detections: dets.len(),
        true_positives: tp,
    }
}

//! PASCAL VOC 2012 AP / mAP (thesis 4.1.6) on small cases worked out by hand.

use jamb::perception::detection::{BoundingBox, Detection};
use jamb::perception::voc_eval::{evaluate_voc, voc_ap, EvalImage};

fn det(class_id: usize, score: f64, x: f64, y: f64) -> Detection {
    Detection {
        class_id,
        class: String::new(),
        score,
        bbox: BoundingBox {
            x1: x,
            y1: y,
            x2: x + 10.0,
            y2: y + 10.0,
        },
    }
}

fn classes(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("c{i}")).collect()
}

#[test]
fn ap_is_the_area_under_the_monotone_curve() {
    // GT: A in image 0; B, C in image 1. Detections by score: hit A, miss, hit B, duplicate B.
    // recall 1/3 1/3 2/3 2/3, precision 1 1/2 2/3 1/2 → AP = 1/3·1 + 1/3·2/3 = 5/9.
    let images = vec![
        EvalImage {
            detections: vec![det(0, 0.9, 0.0, 0.0)],
            ground_truth: vec![det(0, 1.0, 0.0, 0.0)],
        },
        EvalImage {
            detections: vec![
                det(0, 0.8, 100.0, 100.0),
                det(0, 0.7, 50.0, 50.0),
                det(0, 0.6, 51.0, 50.0),
            ],
            ground_truth: vec![det(0, 1.0, 50.0, 50.0), det(0, 1.0, 20.0, 20.0)],
        },
    ];
    let report = evaluate_voc(&images, &classes(1));
    let c = &report.per_class[0];
    assert!((c.ap.unwrap() - 5.0 / 9.0).abs() < 1e-12, "{:?}", c.ap);
    assert_eq!((c.ground_truth, c.detections, c.true_positives), (3, 4, 2));
    assert!((report.map.unwrap() - 5.0 / 9.0).abs() < 1e-12);
}

#[test]
fn iou_must_exceed_one_half() {
    // Shifted by 10/3 px: IoU = (20/3·10) / (200 − 20/3·10) = 0.5 exactly → a false positive.
    let gt = det(0, 1.0, 0.0, 0.0);
    let mut half = det(0, 0.9, 10.0 / 3.0, 0.0);
    let iou = half.bbox.iou(&gt.bbox);
    assert!((iou - 0.5).abs() < 1e-12);
    let report = evaluate_voc(
        &[EvalImage {
            detections: vec![half.clone()],
            ground_truth: vec![gt.clone()],
        }],
        &classes(1),
    );
    assert_eq!(report.per_class[0].ap, Some(0.0));
    half.bbox.x1 -= 0.01;
    half.bbox.x2 -= 0.01;
    let report = evaluate_voc(
        &[EvalImage {
            detections: vec![half],
            ground_truth: vec![gt],
        }],
        &classes(1),
    );
    assert_eq!(report.per_class[0].ap, Some(1.0));
}

#[test]
fn classes_are_kept_apart_and_those_without_ground_truth_skip_the_mean() {
    let images = vec![EvalImage {
        detections: vec![
            det(1, 0.9, 0.0, 0.0),
            det(0, 0.8, 0.0, 0.0),
            det(2, 0.5, 40.0, 0.0),
        ],
        ground_truth: vec![det(0, 1.0, 0.0, 0.0)],
    }];
    let report = evaluate_voc(&images, &classes(3));
    assert_eq!(report.per_class[0].ap, Some(1.0));
    assert_eq!(report.per_class[1].ap, None);
    assert_eq!(report.per_class[2].ap, None);
    assert_eq!(report.map, Some(1.0));
    // A class with ground truth and no detections has AP 0 and pulls the mean down.
    let images = vec![EvalImage {
        detections: vec![det(0, 0.8, 0.0, 0.0)],
        ground_truth: vec![det(0, 1.0, 0.0, 0.0), det(1, 1.0, 30.0, 30.0)],
    }];
    let report = evaluate_voc(&images, &classes(2));
    assert_eq!(report.per_class[1].ap, Some(0.0));
    assert_eq!(report.map, Some(0.5));
    assert_eq!(evaluate_voc(&[], &classes(2)).map, None);
}

#[test]
fn voc_ap_of_simple_curves() {
    assert_eq!(voc_ap(&[], &[]), 0.0);
    assert_eq!(voc_ap(&[1.0], &[1.0]), 1.0);
    // A dip in precision is filled by the later, higher precision.
    let ap = voc_ap(&[0.25, 0.25, 0.5, 0.75], &[1.0, 0.5, 0.667, 0.75]);
    assert!((ap - (0.25 * 1.0 + 0.25 * 0.75 + 0.25 * 0.75)).abs() < 1e-12);
}

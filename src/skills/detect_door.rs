//! `DetectDoor`: captures a head-camera frame and runs the door detector on it, keeping the
//! boxes of the wanted door class and the handles. The frame stays in the session so
//! `EstimateGrasp` uses the cloud the boxes came from.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture, Value};
use crate::perception::Detection;

use super::failures::{fail, robot_failure};
use super::services::Services;
use super::values::DetectionsValue;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "DetectDoor",
    ports: &[
        "door_class",
        "detections",
        "score_threshold",
        "any_door_class",
        "need_handle",
    ],
    defaults,
    run,
};

fn defaults() -> Vec<(&'static str, Value)> {
    vec![
        ("score_threshold", 0.25.into()),
        ("any_door_class", true.into()),
        ("need_handle", true.into()),
    ]
}

/// Handles found in the cloud alone (the geometric detector) inside the doors a trained
/// detector saw without a handle: small, thin handles are its weakest class, and the cloud
/// shows them as protrusions from the door plane.
fn geometric_handles(
    frame: &crate::robot::interface::CameraFrame,
    doors: &[Detection],
) -> Vec<Detection> {
    use crate::perception::geometric_detector::{detect_geometric, GeometricDetectorParams};
    let Ok(cloud) = super::detector::perception_cloud(frame) else {
        return Vec::new();
    };
    let Ok(found) = detect_geometric(&cloud, &GeometricDetectorParams::default()) else {
        return Vec::new();
    };
    found
        .into_iter()
        .filter(|h| {
            let (cx, cy) = h.bbox.center();
            h.is_handle()
                && doors
                    .iter()
                    .any(|d| !d.is_handle() && d.bbox.contains(cx, cy))
        })
        .collect()
}

/// Whether a detector class is the door class a tree asks for. Drawer fronts are detected
/// as cabinet doors (the detector's classes have no drawer).
pub fn class_matches(detected: &str, wanted: &str) -> bool {
    let norm = |s: &str| s.trim().to_ascii_lowercase().replace(['_', '-'], " ");
    let (d, w) = (norm(detected), norm(wanted));
    d == w || (w == "drawer" && d == "cabinet door")
}

fn run(services: Arc<Services>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let door_class: String = ctx.input("door_class")?;
        let threshold: f64 = ctx.input("score_threshold")?;
        let frame = services
            .robot
            .camera
            .capture()
            .await
            .map_err(robot_failure)?;
        let detector = &services.detector;
        let boxes = detector
            .detect(&frame)
            .map_err(|e| fail("DetectorFailed", e.to_string()))?;
        let any_class: bool = ctx.input("any_door_class")?;
        let need_handle: bool = ctx.input("need_handle")?;
        // The best door box, kept for the failure message when nothing passes the threshold.
        let best_door = boxes
            .iter()
            .filter(|d| !d.is_handle())
            .map(|d| d.score)
            .max_by(f64::total_cmp);
        let boxes: Vec<Detection> = boxes.into_iter().filter(|d| d.score >= threshold).collect();
        let wanted = |d: &Detection| {
            d.is_handle() || !detector.knows_classes() || class_matches(&d.class, &door_class)
        };
        // Door classes are the detector's weakest distinction (a cabinet front looks like a
        // small door): when none of the wanted class is in view, any door-like box will do.
        let any_wanted = boxes.iter().any(|d| !d.is_handle() && wanted(d));
        let boxes: Vec<Detection> = if any_wanted || !any_class {
            boxes.into_iter().filter(|d| wanted(d)).collect()
        } else {
            boxes
        };
        let mut boxes = boxes;
        if !boxes.iter().any(|d| d.is_handle()) && detector.knows_classes() {
            boxes.extend(geometric_handles(&frame, &boxes));
        }
        let doors = boxes.iter().filter(|d| !d.is_handle()).count();
        let handles = boxes.len() - doors;
        let id = {
            let mut session = services.session();
            session.frames_taken += 1;
            let id = session.frames_taken;
            session.frame = Some((id, frame.clone()));
            id
        };
        if doors == 0 {
            let best = best_door.map_or(String::new(), |b| {
                format!("; best door box {b:.2}, threshold {threshold:.2}")
            });
            return Err(fail(
                "NoDoorFound",
                format!(
                    "no '{door_class}' in view ({} detector{best})",
                    detector.name()
                ),
            ));
        }
        if handles == 0 && need_handle {
            return Err(fail(
                "NoHandleFound",
                format!("{doors} '{door_class}' box(es) but no handle"),
            ));
        }
        ctx.set_output(
            "detections",
            DetectionsValue {
                frame: id,
                stamp: frame.stamp,
                door_class,
                detector: detector.name().to_string(),
                boxes,
            },
        )
    })
}

#[cfg(test)]
mod tests {
    use super::class_matches;

    #[test]
    fn classes_match_by_name_and_drawers_are_cabinet_fronts() {
        assert!(class_matches("refrigerator door", "refrigerator_door"));
        assert!(class_matches("cabinet door", "drawer"));
        assert!(!class_matches("door", "cabinet door"));
    }
}

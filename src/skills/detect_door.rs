//! `DetectDoor`: captures a head-camera frame and runs the door detector on it, keeping the
//! boxes of the wanted door class and the handles. The frame stays in the run's memory so
//! `EstimateGrasp` uses the cloud the boxes came from.

use std::sync::Arc;

use nalgebra::Point3;

use crate::bt::{LeafContext, LeafFuture, Value};
use crate::perception::Detection;

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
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
        "door_point",
        "door_cut",
    ],
    run,
};

/// Handles found in the cloud alone (the geometric detector) inside the doors a trained
/// detector saw without a handle: small, thin handles are its weakest class, and the cloud
/// shows them as protrusions from the door plane.
fn geometric_handles(
    frame: &crate::robot::interface::CameraFrame,
    doors: &[Detection],
) -> Vec<Detection> {
    use crate::perception::geometric_detector::{detect_geometric, GeometricDetectorParams};
    let Ok(found) = detect_geometric(&frame.cloud, &GeometricDetectorParams::default()) else {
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

/// Where a door box lies in the frame's cloud (odom): the per-axis median of the points in
/// the box's central half, so a tree can turn the camera to the whole door when the box is
/// cut by the image's edge (a wide door seen from near its hinge hides its handle). `None`
/// when the cloud has no points there.
fn door_point(frame: &crate::robot::interface::CameraFrame, door: &Detection) -> Option<[f64; 3]> {
    let cloud = &frame.cloud;
    let (cx, cy) = door.bbox.center();
    let (hw, hh) = (door.bbox.width() / 4.0, door.bbox.height() / 4.0);
    let clamp = |v: f64, n: usize| (v.max(0.0) as usize).min(n.saturating_sub(1));
    let (x1, x2) = (clamp(cx - hw, cloud.width()), clamp(cx + hw, cloud.width()));
    let (y1, y2) = (
        clamp(cy - hh, cloud.height()),
        clamp(cy + hh, cloud.height()),
    );
    let stride = ((x2 - x1).max(y2 - y1) / 40).max(1);
    let mut axes: [Vec<f64>; 3] = Default::default();
    for y in (y1..=y2).step_by(stride) {
        for x in (x1..=x2).step_by(stride) {
            if let Some(p) = cloud.point(x, y) {
                for (axis, v) in axes.iter_mut().zip([p.x, p.y, p.z]) {
                    axis.push(v);
                }
            }
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied()
    };
    let [mx, my, mz] = &mut axes;
    let centre = Point3::new(median(mx)?, median(my)?, median(mz)?);
    let odom = cloud.sensor_pose * centre;
    Some([odom.x, odom.y, odom.z])
}

/// Share of the image's width from its side within which a door box counts as cut by it
/// (a detector's boxes can fall tens of pixels short of a door that runs out of view).
const EDGE_SHARE: f64 = 0.1;

/// Whether a door box reaches the image's left or right edge: the door runs out of view
/// there, and so may its handle.
fn door_cut(door: &Detection, image_width: f64) -> bool {
    let edge = EDGE_SHARE * image_width;
    door.bbox.x1 <= edge || door.bbox.x2 >= image_width - edge
}

/// The most confident door (not handle) box.
fn best_door(boxes: &[Detection]) -> Option<&Detection> {
    boxes
        .iter()
        .filter(|d| !d.is_handle())
        .max_by(|a, b| a.score.total_cmp(&b.score))
}

/// The failure of a view with door boxes but no handle box.
pub fn no_handle(doors: usize, door_class: &str) -> crate::bt::Failure {
    fail(
        "NoHandleFound",
        format!("{doors} '{door_class}' box(es) but no handle"),
    )
}

/// Whether a detector class is the door class a tree asks for. Drawer fronts are detected
/// as cabinet doors (the detector's classes have no drawer).
pub fn class_matches(detected: &str, wanted: &str) -> bool {
    let norm = |s: &str| s.trim().to_ascii_lowercase().replace(['_', '-'], " ");
    let (d, w) = (norm(detected), norm(wanted));
    d == w || (w == "drawer" && d == "cabinet door")
}

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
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
        let best_score = best_door(&boxes).map(|d| d.score);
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
            let mut memory = services.memory();
            memory.frames_taken += 1;
            let id = memory.frames_taken;
            memory.frame = Some((id, frame.clone()));
            id
        };
        if doors == 0 {
            let best = best_score.map_or(String::new(), |b| {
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
            return Err(no_handle(doors, &door_class));
        }
        let door = best_door(&boxes);
        let cut = door.is_some_and(|d| door_cut(d, frame.cloud.width() as f64));
        ctx.set_output("door_cut", cut)?;
        match door.and_then(|d| door_point(&frame, d)) {
            Some(p) => ctx.set_output("door_point", p)?,
            None => ctx.set_output("door_point", Value::Null)?,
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
    use super::{best_door, class_matches, door_cut};
    use crate::perception::detection::BoundingBox;
    use crate::perception::Detection;

    fn door(score: f64, x1: f64, x2: f64) -> Detection {
        Detection {
            class_id: 0,
            class: "door".into(),
            score,
            bbox: BoundingBox::from_center((x1 + x2) / 2.0, 240.0, x2 - x1, 300.0),
        }
    }

    #[test]
    fn a_door_box_near_the_image_side_is_cut_by_it() {
        assert!(!door_cut(&door(0.8, 150.0, 500.0), 640.0));
        assert!(door_cut(&door(0.8, 150.0, 600.0), 640.0));
        assert!(door_cut(&door(0.8, 10.0, 400.0), 640.0));
    }

    #[test]
    fn the_most_confident_door_box_counts() {
        let boxes = [door(0.3, 300.0, 640.0), door(0.8, 150.0, 500.0)];
        assert_eq!(best_door(&boxes).map(|d| d.score), Some(0.8));
        assert!(best_door(&[]).is_none());
    }

    #[test]
    fn classes_match_by_name_and_drawers_are_cabinet_fronts() {
        assert!(class_matches("refrigerator door", "refrigerator_door"));
        assert!(class_matches("cabinet door", "drawer"));
        assert!(!class_matches("door", "cabinet door"));
    }
}

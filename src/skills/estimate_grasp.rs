//! `EstimateGrasp`: the grasp pose of a detected handle from the detections' frame
//! (thesis Alg. 5.2). Among several handles it takes the one nearest the stored handle of a
//! known door, else the one on a door of the wanted class nearest the camera.

use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use crate::bt::{LeafContext, LeafFuture};
use crate::perception::outlier_removal::OutlierRemovalParams;
use crate::perception::pipeline::{estimate_grasps, HandleEstimate, PipelineParams};
use crate::perception::Detection;

use super::detect_door::no_handle;
use super::failures::fail;
use super::run_scope::RunScope;
use super::values::{DetectionsValue, HandleValue, PoseValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "EstimateGrasp",
    ports: &[
        "detections",
        "near",
        "grasp",
        "handle",
        "handle_point",
        "outlier_k",
        "outlier_alpha",
        "voxel_m",
        "plane_threshold_m",
        "grasp_depth_m",
        "handle_box_margin",
    ],
    run,
};

/// Distance from the palm to the centre of the closed fingers of the HSR hand (m): the
/// palm stops this far in front of the handle.
pub const GRASP_DEPTH: f64 = 0.05;

fn params(ctx: &LeafContext, base: &PipelineParams) -> Result<PipelineParams, crate::bt::Failure> {
    let mut p = base.clone();
    p.outlier_removal = OutlierRemovalParams {
        k: ctx.input("outlier_k")?,
        alpha: ctx.input("outlier_alpha")?,
    };
    p.voxel_leaf = ctx.input("voxel_m")?;
    p.door_ransac.distance_threshold = ctx.input("plane_threshold_m")?;
    p.handle_ransac.distance_threshold = p.door_ransac.distance_threshold;
    p.grasp_standoff = ctx.input("grasp_depth_m")?;
    Ok(p)
}

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let detections: DetectionsValue = ctx.input("detections")?;
        let near: Option<[f64; 3]> = ctx.input_opt("near")?;
        let params = params(&ctx, &services.perception)?;
        if !detections.boxes.iter().any(|d| d.is_handle()) {
            return Err(no_handle(detections.boxes.len(), &detections.door_class));
        }
        let frame = services.memory().frame_of(&detections)?;
        let cloud = &frame.cloud;
        let margin: f64 = ctx.input("handle_box_margin")?;
        let boxes: Vec<Detection> = detections
            .boxes
            .iter()
            .map(|d| grown_handle_box(d, margin, cloud.width() as f64, cloud.height() as f64))
            .collect();
        let estimate = estimate_grasps(cloud, &boxes, &params)
            .map_err(|e| fail("DegenerateCloud", e.to_string()))?;
        let camera = Point3::from(frame.camera_pose().translation.vector);
        let handle =
            pick(&estimate.handles, &boxes, near.map(Vector3::from), &camera).ok_or_else(|| {
                let why: Vec<String> = estimate
                    .skipped
                    .iter()
                    .map(|s| s.error.to_string())
                    .collect();
                fail(
                    "NoHandleFound",
                    format!("no handle stands out of a door plane ({})", why.join("; ")),
                )
            })?;
        let door_normal = match handle.door {
            Some(i) => estimate.doors[i].normal.into_inner(),
            None => handle.frame_odom.rotation * Vector3::z(),
        };
        let normal_odom = cloud.sensor_pose.rotation * door_normal;
        let centroid = cloud.sensor_pose * handle.centroid;
        let value = HandleValue {
            door_class: detections.door_class.clone(),
            centroid: centroid.coords.into(),
            orientation: handle.orientation,
            door_normal: normal_odom.into(),
            frame: PoseValue::from_isometry(&handle.frame_odom),
            grasp: PoseValue::from_isometry(&handle.grasp_odom),
        };
        ctx.set_output("grasp", value.grasp)?;
        ctx.set_output("handle_point", value.centroid)?;
        ctx.set_output("handle", value)
    })
}

/// A handle box grown by `margin` of its size on every side, so that it holds door surface
/// around the handle for the plane fit: detectors draw handle boxes tight around the bar.
/// Across a long thin box the growth is at least a quarter of its length (and 4 pixels):
/// otherwise the bar fills the box, the plane fit lands on the bar's face and no handle
/// points stand out of it. Door boxes are returned as they are.
fn grown_handle_box(d: &Detection, margin: f64, width: f64, height: f64) -> Detection {
    if !d.is_handle() {
        return d.clone();
    }
    let across = (0.25 * d.bbox.width().max(d.bbox.height())).max(4.0);
    Detection {
        bbox: d.bbox.grown(margin, across).clipped(width, height),
        ..d.clone()
    }
}

/// Handles whose detection scores at least this share of the best one's compete on
/// distance; weaker ones are left out when no `near` point is given.
pub const COMPARABLE_SCORE: f64 = 0.8;

/// The handle to grasp: nearest `near` when given, else, among the handles detected about
/// as confidently as the best one, the nearest the camera. Distance alone let a weak box
/// win, such as one the geometric detector puts on a cabinet's top edge, which stands out
/// of the cloud and is nearer the camera than the handle.
fn pick<'a>(
    handles: &'a [HandleEstimate],
    boxes: &[Detection],
    near: Option<Vector3<f64>>,
    camera: &Point3<f64>,
) -> Option<&'a HandleEstimate> {
    let distance = |h: &HandleEstimate| {
        let p = h.frame_odom.translation.vector;
        match near {
            Some(n) => (p - n).norm(),
            None => (p - camera.coords).norm(),
        }
    };
    let score = |h: &HandleEstimate| boxes.get(h.detection).map_or(0.0, |d| d.score);
    let best = handles.iter().map(score).fold(0.0, f64::max);
    handles
        .iter()
        .filter(|h| near.is_some() || score(h) >= COMPARABLE_SCORE * best)
        .min_by(|a, b| distance(a).total_cmp(&distance(b)))
}

#[cfg(test)]
mod tests {
    use nalgebra::Isometry3;

    use super::*;
    use crate::perception::grasp::HandleOrientation;
    use crate::perception::BoundingBox;

    fn handle(detection: usize, x: f64) -> HandleEstimate {
        let at = Isometry3::translation(x, 0.0, 0.8);
        HandleEstimate {
            detection,
            orientation: HandleOrientation::Vertical,
            centroid: Point3::new(x, 0.0, 0.8),
            grip: Point3::new(x, 0.0, 0.8),
            points: 40,
            door: None,
            frame_odom: at,
            grasp_odom: at,
            grasp: at,
        }
    }

    fn handle_box(score: f64) -> Detection {
        Detection {
            class_id: 1,
            class: "handle".into(),
            score,
            bbox: BoundingBox::from_center(320.0, 240.0, 10.0, 50.0),
        }
    }

    #[test]
    fn a_weak_box_near_the_camera_loses_to_a_confident_one() {
        let handles = [handle(0, 0.9), handle(1, 1.2), handle(2, 1.25)];
        let boxes = [handle_box(0.3), handle_box(0.6), handle_box(0.55)];
        let camera = Point3::origin();
        // Among the comparable ones (0.6 and 0.55) the nearer one wins.
        let picked = pick(&handles, &boxes, None, &camera).map(|h| h.detection);
        assert_eq!(picked, Some(1));
        // A known handle position still picks by distance alone.
        let near = Some(Vector3::new(0.9, 0.0, 0.8));
        assert_eq!(
            pick(&handles, &boxes, near, &camera).map(|h| h.detection),
            Some(0)
        );
        assert!(pick(&[], &boxes, None, &camera).is_none());
    }
}

//! `ApproachDoor`: where the base should stand to open a door seen off to the side: in
//! front of its handle (or the door's centre when no handle is assigned), `standoff_m`
//! back along the door's normal, facing it. The door plane comes from the detections'
//! frame (thesis Alg. 5.2's door step).

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::bt::{LeafContext, LeafFuture};
use crate::learning::DoorClass;
use crate::perception::pipeline::estimate_grasps;

use super::detect_door::class_matches;
use super::failures::fail;
use super::run_scope::RunScope;
use super::values::{DetectionsValue, PoseValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "ApproachDoor",
    ports: &["detections", "goal", "standoff_m"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let detections: DetectionsValue = ctx.input("detections")?;
        let standoff: f64 = ctx.input("standoff_m")?;
        if !standoff.is_finite() || standoff <= 0.0 {
            return Err(fail("PortType", "standoff_m must be positive"));
        }
        let frame = services.memory().frame_of(&detections)?;
        let cloud = &frame.cloud;
        let estimate = estimate_grasps(cloud, &detections.boxes, &services.perception)
            .map_err(|e| fail("DegenerateCloud", e.to_string()))?;
        // The wanted class first; among drawers and cabinet doors (one detector class) a
        // drawer front is wider than tall and a cabinet door is not; then the best plane.
        let drawer = DoorClass::from_name(&detections.door_class) == Some(DoorClass::Drawer);
        let rank = |i: usize| {
            let d = &detections.boxes[estimate.doors[i].detection];
            let class = class_matches(&d.class, &detections.door_class);
            let shape = (d.bbox.width() > d.bbox.height()) == drawer;
            (class, shape, estimate.doors[i].inliers)
        };
        let door = (0..estimate.doors.len())
            .max_by_key(|&i| rank(i))
            .ok_or_else(|| fail("NoDoorFound", "no door plane could be fitted"))?;
        let to_odom = cloud.sensor_pose;
        let normal = to_odom.rotation * estimate.doors[door].normal.into_inner();
        let target = estimate
            .handles
            .iter()
            .find(|h| h.door == Some(door))
            .map(|h| h.frame_odom.translation.vector)
            .unwrap_or_else(|| (to_odom * estimate.doors[door].centroid).coords);
        let n = Vector3::new(normal.x, normal.y, 0.0)
            .try_normalize(1e-6)
            .ok_or_else(|| fail("DegenerateCloud", "the door plane is not vertical"))?;
        let position = Vector3::new(target.x, target.y, 0.0) - n * standoff;
        let yaw = n.y.atan2(n.x);
        let goal = Isometry3::from_parts(
            Translation3::from(position),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
        );
        ctx.set_output("goal", PoseValue::from_isometry(&goal))
    })
}

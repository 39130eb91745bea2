//! `PlanThroughDoor`: a path for the base from where it stands, through the doorway of the
//! door just opened, to a point beyond it ([`crate::navigation`]). The doorway is estimated
//! from what the mission learned: the model's hinge axis, the handle frame first grasped
//! (the door's plane and which side the robot came from), the opening reached and the
//! direction it opened in.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};

use crate::bt::{LeafContext, LeafFuture};
use crate::navigation::doorway::DoorwayParams;
use crate::navigation::{plan_path, DoorwayEstimate, PathError, PathParams};
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::values::{opens_input, HoldValue, ModelValue, PoseValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "PlanThroughDoor",
    ports: &[
        "hold",
        "model",
        "opening",
        "opens",
        "beyond_m",
        "lateral_m",
        "path",
        "robot_radius_m",
        "clearance_m",
        "edge_margin_m",
        "push_to_rad",
    ],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let model: ModelValue = ctx
            .input_opt("model")?
            .ok_or_else(|| fail("NoModel", "no learned model of the door"))?;
        let hold: Option<HoldValue> = ctx.input_opt("hold")?;
        let anchor = hold
            .and_then(|h| h.anchor)
            .ok_or_else(|| fail("NoModel", "no handle frame from a grasp of this door"))?
            .to_isometry()?;
        let opening: f64 = ctx.input("opening")?;
        let opens = opens_input(&ctx)?.unwrap_or_default();
        let beyond: f64 = ctx.input("beyond_m")?;
        let lateral: f64 = ctx.input("lateral_m")?;
        let params = PathParams {
            robot_radius: ctx.input("robot_radius_m")?,
            clearance: ctx.input("clearance_m")?,
            ..PathParams::default()
        };
        let edge_margin: f64 = ctx.input("edge_margin_m")?;
        // A pushed panel is planned around where the base will have pushed it.
        let push_to: f64 = ctx.input("push_to_rad")?;
        let planned_opening = match opens {
            crate::learning::OpenDirection::Push => opening.max(push_to),
            crate::learning::OpenDirection::Pull => opening,
        };
        let doorway =
            DoorwayEstimate::from_model(&model.model, &anchor, planned_opening, opens, edge_margin)
                .map_err(|why| fail("NotARoomDoor", why))?;
        let base = services
            .robot
            .frames
            .pose_of(frames::BASE_FOOTPRINT, frames::ODOM)
            .map_err(robot_failure)?;
        let start = Vector2::new(base.translation.x, base.translation.y);
        let goal = doorway.point(beyond, lateral);
        let plan = doorway.floor_plan(&DoorwayParams::default());
        let points = plan_path(&plan, start, goal, &params).map_err(|e| match e {
            PathError::BadInput(why) => fail("PortType", why),
            other => fail("NoPath", other.to_string()),
        })?;
        // Face along the way; at the goal, face on through the doorway.
        let facing_through = doorway.inward.y.atan2(doorway.inward.x);
        let path: Vec<PoseValue> = points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let yaw = match points.get(i + 1) {
                    Some(next) if i + 2 < points.len() => (next.y - p.y).atan2(next.x - p.x),
                    _ => facing_through,
                };
                PoseValue::from_isometry(&Isometry3::from_parts(
                    Translation3::new(p.x, p.y, 0.0),
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
                ))
            })
            .collect();
        ctx.set_output("path", path)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learning::{ArticulationModel, OpenDirection};

    #[test]
    fn the_doorway_comes_from_the_hinge_and_the_first_grasp() {
        // A door in the plane x = 1 facing −x, hinged at y = 0.45; the handle 0.8 m from
        // the hinge, 6 cm in front of the panel, its frame's z pointing into the door (+x).
        let model = ArticulationModel::Revolute {
            center: Vector3::new(1.0, 0.45, 1.0),
            axis: Vector3::z(),
            radius: 0.8,
            reference: Vector3::x(),
        };
        let anchor = Isometry3::from_parts(
            Translation3::new(0.94, -0.35, 1.0),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2),
        );
        let d =
            DoorwayEstimate::from_model(&model, &anchor, 1.5, OpenDirection::Push, 0.05).unwrap();
        assert!((d.inward - Vector2::new(1.0, 0.0)).norm() < 1e-9);
        assert!((d.along - Vector2::new(0.0, -1.0)).norm() < 1e-9);
        assert!((d.width - 0.85).abs() < 1e-9);
        assert!(d.panel_length > d.width);
        let drawer = ArticulationModel::Prismatic {
            origin: Vector3::zeros(),
            direction: Vector3::x(),
        };
        assert!(
            DoorwayEstimate::from_model(&drawer, &anchor, 0.3, OpenDirection::Pull, 0.05).is_err()
        );
    }
}

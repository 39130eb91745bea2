//! `OpenWithTSR`: one opening step along the current hypothesis inside its Task Space
//! Region, the hand compliant across the motion ([`crate::manipulation::opening_step`]).
//! It extends the handle trajectory and reports the opening reached so far; a constraint
//! force past the limit is a `ModelMismatch` (the trajectory keeps the evidence).

use std::sync::Arc;

use nalgebra::{Vector2, Vector3};

use crate::bt::{LeafContext, LeafFuture};
use crate::learning::models::unwrap_angle;
use crate::learning::{ArticulationModel, OpenDirection};
use crate::manipulation::BaseKeepOut;
use crate::manipulation::{opening_step, OpeningStepError, OpeningStepParams};
use crate::navigation::doorway::DoorwayParams;
use crate::navigation::{DoorwayEstimate, FloorPlan, Obstacle};

use super::failures::{fail, robot_failure};
use super::grasp_offset::RawTrajectory;
use super::run_scope::RunScope;
use super::values::{
    opens_input, tare_or_take, trajectory_points, HoldValue, ModelValue, TrajectoryValue,
};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "OpenWithTSR",
    ports: &[
        "hold",
        "model",
        "opens",
        "trajectory",
        "opening",
        "handle_at",
        "step_rad",
        "step_m",
        "mismatch_force_n",
        "walk_with_door",
    ],
    run,
};

/// The opening the trajectory shows along `model`: the angle swept for a revolute model,
/// the distance along the axis for a prismatic one, the straight distance without a model.
pub fn opening_along(model: Option<&ArticulationModel>, points: &[Vector3<f64>]) -> f64 {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return 0.0;
    };
    match model {
        Some(m @ ArticulationModel::Revolute { .. }) => {
            let mut previous = m.configuration(first);
            let start = previous;
            for p in &points[1..] {
                previous = unwrap_angle(m.configuration(p), previous);
            }
            (previous - start).abs()
        }
        Some(ArticulationModel::Prismatic { direction, .. }) => (last - first).dot(direction).abs(),
        _ => (last - first).norm(),
    }
}

/// The HSR's footprint radius and the margin the base keeps while opening (m).
const BASE_ROOM: f64 = 0.215 + 0.02;

/// Where the base must not go while opening: once the model is a hinge, the wall beside the
/// doorway and the panel (and a pushed door's base drifts to the doorway's middle, which it
/// will have to pass); before that, across the door's plane through the handle first
/// grasped.
fn keep_out(
    model: Option<&ModelValue>,
    hold: Option<&HoldValue>,
    opens: OpenDirection,
) -> Option<BaseKeepOut> {
    let anchor = hold?.anchor?.to_isometry().ok()?;
    let hinged =
        model.and_then(|m| DoorwayEstimate::from_model(&m.model, &anchor, 0.0, opens, 0.05).ok());
    let Some(doorway) = hinged else {
        let handle = Vector2::new(anchor.translation.x, anchor.translation.y);
        let inward = anchor.rotation * Vector3::z();
        let inward = Vector2::new(inward.x, inward.y).try_normalize(1e-6)?;
        let along = Vector2::new(-inward.y, inward.x) * 5.0;
        let depth = inward * (DoorwayParams::default().wall_depth / 2.0);
        return Some(BaseKeepOut {
            walls: FloorPlan {
                obstacles: Obstacle::segment(
                    "door plane",
                    handle - along + depth,
                    handle + along + depth,
                    DoorwayParams::default().wall_depth,
                )
                .into_iter()
                .collect(),
            },
            panel: None,
            radius: BASE_ROOM,
            drift_to: None,
        });
    };
    Some(BaseKeepOut {
        walls: doorway.walls(&DoorwayParams::default()),
        panel: Some((doorway.hinge, doorway.panel_length)),
        radius: BASE_ROOM,
        drift_to: (opens == OpenDirection::Push).then_some((doorway.middle(), doorway.inward)),
    })
}

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let model: Option<ModelValue> = ctx.input_opt("model")?;
        let trajectory: TrajectoryValue = ctx.input_opt("trajectory")?.unwrap_or_default();
        let params = OpeningStepParams {
            angle_increment: ctx.input("step_rad")?,
            distance_increment: ctx.input("step_m")?,
            constraint_force_limit: ctx.input("mismatch_force_n")?,
            direction: opens_input(&ctx)?.unwrap_or_default(),
            ..OpeningStepParams::default()
        };
        let robot = &services.robot;
        let hold: Option<HoldValue> = ctx.input_opt("hold")?;
        // Walking with the door: the base carries the arm along with the hand, kept off the
        // wall and the panel.
        let walk: bool = ctx.input("walk_with_door")?;
        let params = OpeningStepParams {
            base_follow: walk,
            keep_out: if walk {
                keep_out(model.as_ref(), hold.as_ref(), params.direction)
            } else {
                None
            },
            ..params
        };
        let tare = tare_or_take(hold.map(|h| h.tare), robot).await?;
        let grasp = hold.map_or(0, |h| h.grasp);
        let hypothesis = model.as_ref().map(|m| m.model);
        let step = {
            let mut motion = services.motion.lock().await;
            opening_step(
                robot,
                &mut motion.planner,
                hypothesis.as_ref(),
                &tare,
                &params,
            )
            .await
        };
        let record = step.map_err(|e| match e {
            OpeningStepError::Robot(r) => {
                let failure = robot_failure(r);
                if failure.code == "GripperSlipped" {
                    services.memory().slips += 1;
                }
                failure
            }
            OpeningStepError::Plan(p) => fail("IkUnreachable", p.to_string()),
            OpeningStepError::Input(i) => fail("IkUnreachable", i.to_string()),
        })?;
        // After a re-grasp the trajectory goes on following the first grasp's point, the
        // whole of it followed again along this step's hypothesis.
        let trajectory: TrajectoryValue = {
            let mut memory = services.memory();
            let mut raw = match memory.raw_trajectory.take() {
                Some(raw) if raw.written == trajectory => raw,
                _ => RawTrajectory::starting(trajectory_points(&trajectory), grasp),
            };
            raw.extend_poses(grasp, &record.handle_positions, &record.handle_orientations);
            raw.written = raw
                .followed(hypothesis.as_ref())
                .iter()
                .map(|p| [p.x, p.y, p.z])
                .collect();
            let written = raw.written.clone();
            memory.raw_trajectory = Some(raw);
            written
        };
        let opening = opening_along(hypothesis.as_ref(), &trajectory_points(&trajectory));
        ctx.set_output("trajectory", &trajectory)?;
        ctx.set_output("opening", opening)?;
        // Where the hand holds the handle now (a re-grasp looks for it there).
        if let Some(last) = record.handle_positions.last() {
            ctx.set_output("handle_at", [last.x, last.y, last.z])?;
        }
        if record.mismatch {
            services.memory().mismatches += 1;
            return Err(fail(
                "ModelMismatch",
                format!(
                    "constraint force {:.1} N passed {:.1} N following the {} hypothesis",
                    record.max_constraint_force,
                    params.constraint_force_limit,
                    hypothesis.map_or("straight", |m| m.kind().name())
                ),
            ));
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_opening_is_measured_along_the_model() {
        let model = ArticulationModel::Revolute {
            center: Vector3::zeros(),
            axis: Vector3::z(),
            radius: 1.0,
            reference: Vector3::x(),
        };
        let arc: Vec<Vector3<f64>> = (0..=10)
            .map(|i| {
                let a = -0.3 * i as f64;
                Vector3::new(a.cos(), a.sin(), 0.5)
            })
            .collect();
        assert!((opening_along(Some(&model), &arc) - 3.0).abs() < 1e-9);
        let line = [Vector3::zeros(), Vector3::new(0.0, 0.2, 0.0)];
        let drawer = ArticulationModel::Prismatic {
            origin: Vector3::zeros(),
            direction: Vector3::y(),
        };
        assert!((opening_along(Some(&drawer), &line) - 0.2).abs() < 1e-12);
        assert!((opening_along(None, &line) - 0.2).abs() < 1e-12);
        assert_eq!(opening_along(None, &[]), 0.0);
    }
}

//! `RecordSemanticMap`: stores the opened door — class, the handle pose when it was first
//! grasped, the learned model refined by this opening (its posterior over visits), the
//! trajectory, the opening, which way it opens and whether it closes by itself —
//! and adds the trajectory to the class's experiences (Algorithm 6.2), so the next opening
//! starts with a prior.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::learning::priors::in_handle_frame;
use crate::learning::DoorClass;
use crate::semantic_map::{DoorRecord, HandlePose};

use super::failures::fail;
use super::run_scope::RunScope;
use super::values::{opens_input, trajectory_points, HoldValue, ModelValue, TrajectoryValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "RecordSemanticMap",
    ports: &[
        "door_class",
        "door",
        "hold",
        "model",
        "trajectory",
        "opening",
        "self_closing",
        "opens",
        "door_id",
    ],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let door_class: String = ctx.input("door_class")?;
        let model: Option<ModelValue> = ctx.input_opt("model")?;
        let trajectory: TrajectoryValue = ctx.input_opt("trajectory")?.unwrap_or_default();
        let opening: f64 = ctx.input("opening")?;
        let self_closing: Option<bool> = ctx.input_opt("self_closing")?;
        let opens = opens_input(&ctx)?;
        let class = DoorClass::from_name(&door_class)
            .ok_or_else(|| fail("PortType", format!("unknown door class '{door_class}'")))?;
        let known = ctx.input_opt::<DoorRecord>("door")?.map(|d| d.id);
        let anchor = ctx.input_opt::<HoldValue>("hold")?.and_then(|h| h.anchor);
        let Some(anchor) = anchor else {
            return Err(fail("StoreFailed", "no handle was grasped in this mission"));
        };
        let handle_frame = anchor.to_isometry()?;
        let points = trajectory_points(&trajectory);
        let fit = services.fit;
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs() as i64);
        let stored = services.with_map(|map| {
            let id = match &known {
                Some(id) => id.clone(),
                None => {
                    let n = map.doors_of_class(class)?.len();
                    format!("{}-{}", class.name(), n + 1)
                }
            };
            let mut record = map.door(&id)?.unwrap_or_else(|| {
                DoorRecord::new(&id, class, HandlePose::from_isometry(&handle_frame))
            });
            if known.is_none() {
                record.handle_pose = HandlePose::from_isometry(&handle_frame);
            }
            // One door, one model: this opening refines the stored posterior.
            record.refine_model(model.map(|m| m.model), &points, fit.sigma);
            record.opening = Some(opening);
            if self_closing.is_some() {
                record.self_closing = self_closing;
            }
            if opens.is_some() {
                record.opens = opens;
            }
            record.last_opened_unix = Some(now);
            map.upsert_door(&record)?;
            Ok(id)
        });
        let id = match stored {
            None => return Err(fail("StoreFailed", "no semantic map is configured")),
            Some(Err(e)) => return Err(fail("StoreFailed", e.to_string())),
            Some(Ok(id)) => id,
        };
        if points.len() >= 3 {
            let local = in_handle_frame(&points, &handle_frame);
            if let Some(Err(e)) = services.with_map(|map| {
                map.learn_experience(class, &local, &fit)
                    .map(|_| ())
                    .map_err(|e| crate::semantic_map::MapError::InvalidRecord {
                        id: "<experiences>".into(),
                        why: e.to_string(),
                    })
            }) {
                return Err(fail("StoreFailed", e.to_string()));
            }
        }
        services.memory().known_door = Some(id.clone());
        ctx.set_output("door_id", id)
    })
}

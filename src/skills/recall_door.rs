//! `RecallDoor`: looks up the semantic map for a stored door of the wanted class near the
//! robot, and offers its handle position (where to look and which handle to take), its
//! learned model (the first hypothesis) and which way it opens (the way tried first).

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::learning::DoorClass;
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::values::ModelValue;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "RecallDoor",
    ports: &[
        "door_class",
        "door",
        "prior",
        "handle_position",
        "opens",
        "max_distance_m",
    ],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let door_class: String = ctx.input("door_class")?;
        let max_distance: f64 = ctx.input("max_distance_m")?;
        let class = DoorClass::from_name(&door_class)
            .ok_or_else(|| fail("PortType", format!("unknown door class '{door_class}'")))?;
        let base = services
            .robot
            .frames
            .pose_of(frames::BASE_FOOTPRINT, frames::ODOM)
            .map_err(robot_failure)?;
        let here = base.translation.vector;
        let found = services
            .with_map(|m| m.doors_of_class(class))
            .transpose()
            .map_err(|e| fail("StoreFailed", e.to_string()))?
            .unwrap_or_default();
        // Nearest in the floor plane: handle heights differ, positions on the map do not.
        let nearest = found
            .into_iter()
            .map(|d| {
                let p = d.handle_pose.position;
                let distance = (p.x - here.x).hypot(p.y - here.y);
                (d, distance)
            })
            .filter(|(_, distance)| *distance <= max_distance)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((door, _)) = nearest else {
            return Err(fail(
                "UnknownDoor",
                format!("no stored '{door_class}' within {max_distance} m"),
            ));
        };
        services.memory().known_door = Some(door.id.clone());
        let p = door.handle_pose.position;
        ctx.set_output("handle_position", [p.x, p.y, p.z])?;
        if let Some(opens) = door.opens {
            ctx.set_output("opens", opens.name())?;
        }
        if let Some(model) = door.model {
            ctx.set_output(
                "prior",
                ModelValue {
                    model,
                    posterior: 1.0,
                    observations: door.trajectory.len(),
                },
            )?;
        }
        ctx.set_output("door", &door)
    })
}

//! `IsDoorOpen`: a condition on the opening reached so far against the target. The opening
//! is measured along the learned model, so it only counts when the model is of the kind the
//! door class opens by (hinged doors revolute, drawers prismatic) and the learner is sure
//! of it: an early, uncertain fit (a short arc fitted by a tiny circle) overstates the angle.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::learning::ModelKind;

use super::failures::fail;
use super::run_scope::RunScope;
use super::values::ModelValue;
use super::SkillDef;

/// Posterior the model needs before its opening counts.
pub const MIN_POSTERIOR: f64 = 0.95;

pub const DEF: SkillDef = SkillDef {
    name: "IsDoorOpen",
    ports: &["opening", "target", "model", "door_class", "min_posterior"],
    run,
};

/// The kind a door class opens by.
pub fn expected_kind(door_class: &str) -> ModelKind {
    if crate::learning::DoorClass::from_name(door_class) == Some(crate::learning::DoorClass::Drawer)
    {
        ModelKind::Prismatic
    } else {
        ModelKind::Revolute
    }
}

fn run(_services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let opening: f64 = ctx.input("opening")?;
        let target: f64 = ctx.input("target")?;
        let model: Option<ModelValue> = ctx.input_opt("model")?;
        let door_class: String = ctx.input("door_class")?;
        let min_posterior: f64 = ctx.input("min_posterior")?;
        let want = expected_kind(&door_class);
        let trusted = model
            .as_ref()
            .is_some_and(|m| m.kind() == want && m.posterior >= min_posterior);
        if opening >= target && trusted {
            Ok(())
        } else if opening >= target {
            Err(fail(
                "NotOpenYet",
                format!(
                    "opening {opening:.3} of {target:.3}, but along an unconfirmed model ({})",
                    model.map_or("none".to_string(), |m| format!(
                        "{} at posterior {:.2}",
                        m.kind().name(),
                        m.posterior
                    ))
                ),
            ))
        } else {
            Err(fail(
                "NotOpenYet",
                format!("opening {opening:.3} of {target:.3}"),
            ))
        }
    })
}

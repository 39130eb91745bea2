//! `IsDoorOpen`: a condition on the opening reached so far against the target.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::fail;
use super::services::Services;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "IsDoorOpen",
    ports: &["opening", "target"],
    defaults: Vec::new,
    run,
};

fn run(_services: Arc<Services>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let opening: f64 = ctx.input("opening")?;
        let target: f64 = ctx.input("target")?;
        if opening >= target {
            Ok(())
        } else {
            Err(fail(
                "NotOpenYet",
                format!("opening {opening:.3} of {target:.3}"),
            ))
        }
    })
}

//! `ReachIK`: moves the palm to a pose (optionally stopping short along the pose's approach
//! axis, for a pre-grasp) with whole-body IK.

use std::sync::Arc;

use nalgebra::Translation3;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::fail;
use super::motion::move_hand;
use super::run_scope::RunScope;
use super::values::PoseValue;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "ReachIK",
    ports: &["target", "standoff_m"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let target: PoseValue = ctx.input("target")?;
        let standoff: f64 = ctx.input("standoff_m")?;
        if !standoff.is_finite() {
            return Err(fail("PortType", "standoff_m must be finite"));
        }
        let pose = target.to_isometry()? * Translation3::new(0.0, 0.0, -standoff);
        move_hand(&services, &pose).await
    })
}

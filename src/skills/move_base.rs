//! `MoveBase`: drives the omni base to a planar pose in `odom`.

use crate::bt::{LeafContext, LeafFuture};
use std::sync::Arc;

use super::motion::within_time;
use super::run_scope::RunScope;
use super::values::PoseValue;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "MoveBase",
    ports: &["goal", "max_duration_s"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let goal: PoseValue = ctx.input("goal")?;
        let limit: f64 = ctx.input("max_duration_s")?;
        let goal = goal.to_isometry()?;
        let robot = &services.robot;
        within_time(robot, limit, robot.base.move_to(goal), || {
            format!("the base did not arrive within {limit} s")
        })
        .await
    })
}

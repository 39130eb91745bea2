//! `MoveBase`: drives the omni base to a planar pose in `odom`.

use crate::bt::{LeafContext, LeafFuture};
use std::sync::Arc;

use super::failures::{fail, robot_failure};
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
        let motion = robot.base.move_to(goal);
        let deadline = robot.clock.sleep(limit);
        futures::pin_mut!(motion, deadline);
        match futures::future::select(motion, deadline).await {
            futures::future::Either::Left((result, _)) => result.map_err(robot_failure),
            futures::future::Either::Right(_) => Err(fail(
                "ControllerRejected",
                format!("the base did not arrive within {limit} s"),
            )),
        }
    })
}

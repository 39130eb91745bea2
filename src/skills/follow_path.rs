//! `FollowPath`: drives the base through a path's poses in turn.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::fail;
use super::motion::within_time;
use super::run_scope::RunScope;
use super::values::PoseValue;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "FollowPath",
    ports: &["path", "max_duration_s"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let path: Vec<PoseValue> = ctx.input("path")?;
        let limit: f64 = ctx.input("max_duration_s")?;
        if path.is_empty() {
            return Err(fail("PortType", "the path has no poses"));
        }
        let goals = path
            .iter()
            .map(PoseValue::to_isometry)
            .collect::<Result<Vec<_>, _>>()?;
        let robot = &services.robot;
        let drive = async {
            for goal in goals {
                robot.base.move_to(goal).await?;
            }
            Ok(())
        };
        within_time(robot, limit, drive, || {
            format!("the base did not reach the path's end within {limit} s")
        })
        .await
    })
}

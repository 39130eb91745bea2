//! `Release`: opens the gripper.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::robot_failure;
use super::run_scope::RunScope;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "Release",
    ports: &[],
    run,
};

fn run(services: Arc<RunScope>, _ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        services.robot.gripper.open().await.map_err(robot_failure)?;
        Ok(())
    })
}

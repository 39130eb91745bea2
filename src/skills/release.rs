//! `Release`: opens the gripper.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::robot_failure;
use super::services::Services;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "Release",
    ports: &[],
    defaults: Vec::new,
    run,
};

fn run(services: Arc<Services>, _ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        services.robot.gripper.open().await.map_err(robot_failure)?;
        services.session().tare = None;
        Ok(())
    })
}

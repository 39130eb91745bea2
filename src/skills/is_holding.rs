//! `IsHolding`: a condition that holds while the gripper has the handle.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "IsHolding",
    ports: &[],
    run,
};

fn run(services: Arc<RunScope>, _ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let state = services
            .robot
            .gripper
            .state()
            .await
            .map_err(robot_failure)?;
        if state.holding {
            Ok(())
        } else {
            Err(fail("NotHolding", "the gripper is empty"))
        }
    })
}

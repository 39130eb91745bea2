//! `Retreat`: backs the open hand out along the palm's −z, then (optionally) folds the arm
//! into the transport pose, so the hand leaves the door's swept volume.

use std::sync::Arc;

use nalgebra::Translation3;

use crate::bt::{LeafContext, LeafFuture};
use crate::robot::hsr;
use crate::robot::interface::frames;

use super::failures::robot_failure;
use super::motion::{current_joints, follow, move_hand};
use super::run_scope::RunScope;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "Retreat",
    ports: &["distance_m", "fold"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let distance: f64 = ctx.input("distance_m")?;
        let fold: bool = ctx.input("fold")?;
        let robot = &services.robot;
        let hand = robot
            .frames
            .pose_of(frames::HAND_PALM, frames::ODOM)
            .map_err(robot_failure)?;
        move_hand(&services, &(hand * Translation3::new(0.0, 0.0, -distance))).await?;
        if fold {
            let names: Vec<String> = hsr::FOLDED_ARM.iter().map(|(n, _)| n.to_string()).collect();
            let q1: Vec<f64> = hsr::FOLDED_ARM.iter().map(|(_, q)| *q).collect();
            let q0 = current_joints(robot, &names).await?;
            follow(robot, names, &q0, q1).await?;
        }
        Ok(())
    })
}

//! `Grasp`: closes the gripper and checks that it holds the handle. Its `hold` output
//! carries the wrench zero at rest, where the palm closed, the grasp's number, and the
//! frame of the handle first grasped in this run (which anchors the learner's priors).

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::manipulation::Tare;
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::values::{HandleValue, HoldValue};
use super::SkillDef;

/// Grip force (N): the HSR hand's grasp force, which holds `0.8 × 30 = 24` N on a handle.
pub const GRASP_FORCE: f64 = 30.0;

pub const DEF: SkillDef = SkillDef {
    name: "Grasp",
    ports: &["handle", "hold", "force_n"],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let force: f64 = ctx.input("force_n")?;
        let robot = &services.robot;
        let holding = robot.gripper.grasp(force).await.map_err(robot_failure)?;
        if !holding {
            robot.gripper.open().await.map_err(robot_failure)?;
            return Err(fail("GraspMissed", "the gripper closed on nothing"));
        }
        let tare = Tare::take(robot).await.map_err(robot_failure)?;
        let palm = robot
            .frames
            .pose_of(frames::HAND_PALM, frames::ODOM)
            .map_err(robot_failure)?;
        let handle: Option<HandleValue> = ctx.input_opt("handle")?;
        let previous: Option<HoldValue> = ctx.input_opt("hold")?;
        let p = palm.translation.vector;
        let hold = HoldValue {
            tare,
            point: [p.x, p.y, p.z],
            grasp: previous.as_ref().map_or(1, |h| h.grasp + 1),
            anchor: previous.and_then(|h| h.anchor).or(handle.map(|h| h.frame)),
            grasped_tare: Some(tare),
        };
        ctx.set_output("hold", hold)?;
        Ok(())
    })
}

//! `Grasp`: closes the gripper and checks that it holds the handle; the wrench at rest is
//! then the zero for the opening steps.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture, Value};
use crate::manipulation::Tare;
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::services::Services;
use super::SkillDef;

/// Grip force (N): the HSR hand's grasp force, which holds `0.8 × 30 = 24` N on a handle.
pub const GRASP_FORCE: f64 = 30.0;

pub const DEF: SkillDef = SkillDef {
    name: "Grasp",
    ports: &["force_n"],
    defaults,
    run,
};

fn defaults() -> Vec<(&'static str, Value)> {
    vec![("force_n", GRASP_FORCE.into())]
}

fn run(services: Arc<Services>, ctx: LeafContext) -> LeafFuture {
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
        let mut session = services.session();
        session.tare = Some(tare);
        session.grasp_point = Some(palm.translation.vector);
        session.grasps += 1;
        if session.first_handle.is_none() {
            session.first_handle = session.last_handle.clone();
        }
        Ok(())
    })
}

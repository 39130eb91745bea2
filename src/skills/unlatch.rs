//! `Unlatch`: frees the grasped handle by turning the wrist under a torque limit and
//! confirms it with a short move, which finds whether the door opens by pulling or by
//! pushing (thesis 5.2.2; [`crate::manipulation::unlatch`]).

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::manipulation::{unlatch, Release, Tare, UnlatchError, UnlatchParams};
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::grasp_offset::RawTrajectory;
use super::run_scope::RunScope;
use super::values::{opens_input, trajectory_points, HoldValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "Unlatch",
    ports: &[
        "hold",
        "turn",
        "opens",
        "trajectory",
        "turn_angle_rad",
        "torque_threshold_nm",
        "pull_distance_m",
        "pull_force_limit_n",
        "min_displacement_m",
    ],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let params = UnlatchParams {
            turn_angle: ctx.input("turn_angle_rad")?,
            torque_threshold: ctx.input("torque_threshold_nm")?,
            pull_distance: ctx.input("pull_distance_m")?,
            pull_force_limit: ctx.input("pull_force_limit_n")?,
            min_displacement: ctx.input("min_displacement_m")?,
            first_direction: opens_input(&ctx)?.unwrap_or_default(),
            ..UnlatchParams::default()
        };
        let robot = &services.robot;
        let report = {
            let mut motion = services.motion.lock().await;
            unlatch(robot, &mut motion.ik, &params).await
        };
        let report = report.map_err(|e| match e {
            UnlatchError::Blocked { .. } => fail("DoorBlocked", e.to_string()),
            UnlatchError::NotFree { .. } => fail("Latched", e.to_string()),
            UnlatchError::BadParameter(m) => fail("PortType", m),
            UnlatchError::Ik(m) => fail("IkUnreachable", m),
            UnlatchError::Robot(r) => robot_failure(r),
        })?;
        // The handle's path so far: the grasp, and where the confirming pull left it (the
        // arm holds it stiff now, so the palm is where the hand holds the handle), so the
        // opening is counted from the grasp.
        let hold: Option<HoldValue> = ctx.input_opt("hold")?;
        let mut trajectory = Vec::new();
        if let Some(hold) = &hold {
            let palm = robot
                .frames
                .pose_of(frames::HAND_PALM, frames::ODOM)
                .map_err(robot_failure)?;
            let p = palm.translation.vector;
            trajectory = vec![hold.point, [p.x, p.y, p.z]];
        }
        // The free handle no longer pulls on the hand: the wrench zero of the steps.
        let tare = Tare::take(robot).await.map_err(robot_failure)?;
        let grasp = hold.as_ref().map_or(0, |h| h.grasp);
        if let Some(hold) = hold {
            ctx.set_output("hold", HoldValue { tare, ..hold })?;
        }
        {
            let mut memory = services.memory();
            let mut raw = RawTrajectory::starting(trajectory_points(&trajectory), grasp);
            raw.written = trajectory.clone();
            memory.raw_trajectory = Some(raw);
        }
        let turn = match report.release {
            Release::Turned { direction } => direction * params.turn_angle,
            Release::FixedHandle => 0.0,
        };
        services.memory().opens = Some((report.opens, report.blocked_force.is_some()));
        ctx.set_output("opens", report.opens.name())?;
        ctx.set_output("trajectory", trajectory)?;
        ctx.set_output("turn", turn)
    })
}

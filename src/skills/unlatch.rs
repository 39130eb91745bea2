//! `Unlatch`: frees the grasped handle by turning the wrist under a torque limit and
//! confirms it with a short pull (thesis 5.2.2; [`crate::manipulation::unlatch`]).

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture, Value};
use crate::manipulation::unlatch::{command_roll, wrist_roll};
use crate::manipulation::wrench::held_point;
use crate::manipulation::{unlatch, Release, Tare, UnlatchError, UnlatchParams};
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::grasp_offset::RawTrajectory;
use super::services::Services;
use super::values::trajectory_points;
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "Unlatch",
    ports: &[
        "turn",
        "trajectory",
        "turn_angle_rad",
        "torque_threshold_nm",
        "pull_distance_m",
        "pull_force_limit_n",
        "min_displacement_m",
    ],
    defaults,
    run,
};

fn defaults() -> Vec<(&'static str, Value)> {
    let p = UnlatchParams::default();
    vec![
        ("turn_angle_rad", p.turn_angle.into()),
        ("torque_threshold_nm", p.torque_threshold.into()),
        ("pull_distance_m", p.pull_distance.into()),
        ("pull_force_limit_n", p.pull_force_limit.into()),
        ("min_displacement_m", p.min_displacement.into()),
    ]
}

fn run(services: Arc<Services>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let params = UnlatchParams {
            turn_angle: ctx.input("turn_angle_rad")?,
            torque_threshold: ctx.input("torque_threshold_nm")?,
            pull_distance: ctx.input("pull_distance_m")?,
            pull_force_limit: ctx.input("pull_force_limit_n")?,
            min_displacement: ctx.input("min_displacement_m")?,
            ..UnlatchParams::default()
        };
        let robot = &services.robot;
        let report = {
            let mut motion = services.motion.lock().await;
            unlatch(robot, &mut motion.ik, &params).await
        };
        let report = report.map_err(|e| match e {
            UnlatchError::PushDoor { .. } => fail("PushDoor", e.to_string()),
            UnlatchError::NotFree { .. } => fail("Latched", e.to_string()),
            UnlatchError::BadParameter(m) => fail("PortType", m),
            UnlatchError::Ik(m) => fail("IkUnreachable", m),
            UnlatchError::Robot(r) => robot_failure(r),
        })?;
        // The door is ajar and cannot latch again: let the handle turn back so its spring
        // does not load the grasp while opening, then zero the wrench there.
        if let Release::Turned { direction } = report.release {
            let roll = wrist_roll(robot).await.map_err(robot_failure)?;
            command_roll(robot, roll - direction * params.turn_angle, 1.0)
                .await
                .map_err(robot_failure)?;
        }
        // The handle's path so far: the grasp, and where the confirming pull left it (the
        // palm plus its compliant deflection), so the opening is counted from the grasp.
        let (grasp_tare, grasp_point) = {
            let s = services.session();
            (s.tare, s.grasp_point)
        };
        let mut trajectory = Vec::new();
        if let (Some(tare), Some(start)) = (grasp_tare, grasp_point) {
            let palm = robot
                .frames
                .pose_of(frames::HAND_PALM, frames::ODOM)
                .map_err(robot_failure)?;
            let f = tare.read(robot).await.map_err(robot_failure)?.force;
            let now = held_point(&palm, &f, &params.pull_compliance);
            trajectory = vec![[start.x, start.y, start.z], [now.x, now.y, now.z]];
        }
        let tare = Tare::take(robot).await.map_err(robot_failure)?;
        {
            let mut session = services.session();
            session.tare = Some(tare);
            let mut raw = RawTrajectory::starting(trajectory_points(&trajectory), session.grasps);
            raw.written = trajectory.clone();
            session.raw_trajectory = Some(raw);
        }
        let turn = match report.release {
            Release::Turned { direction } => direction * params.turn_angle,
            Release::FixedHandle => 0.0,
        };
        ctx.set_output("trajectory", trajectory)?;
        ctx.set_output("turn", turn)
    })
}

//! `FeelCloser`: with the opening reached and the handle still held, tells whether the door
//! closes by itself once let go ([`crate::manipulation::feel_closer`]): the tree then holds it
//! open instead of reporting an open door that swings shut behind the robot.

use std::sync::Arc;

use crate::bt::{LeafContext, LeafFuture};
use crate::manipulation::{feel_closer, CloserParams, FeelCloserError};

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::values::{opens_input, tare_or_take, HoldValue, ModelValue};
use super::SkillDef;

pub const DEF: SkillDef = SkillDef {
    name: "FeelCloser",
    ports: &[
        "hold",
        "model",
        "opens",
        "self_closing",
        "pull_back_n",
        "threshold_n",
        "samples",
    ],
    run,
};

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let model: ModelValue = ctx.input_opt("model")?.ok_or_else(|| {
            fail(
                "NoModel",
                "no kinematic model to feel the door's pull along",
            )
        })?;
        let samples: i64 = ctx.input("samples")?;
        let params = CloserParams {
            threshold_n: ctx.input("threshold_n")?,
            samples: usize::try_from(samples).unwrap_or(0),
            ..CloserParams::default()
        };
        let robot = &services.robot;
        let hold: Option<HoldValue> = ctx.input_opt("hold")?;
        // The zero from before the door was pulled: a closer's pull is all of it.
        let tare = tare_or_take(hold.map(|h| h.grasped_tare.unwrap_or(h.tare)), robot).await?;
        let opens = opens_input(&ctx)?.unwrap_or_default();
        let reading = feel_closer(robot, &model.model, opens, &tare, &params)
            .await
            .map_err(|e| match e {
                FeelCloserError::Robot(r) => robot_failure(r),
                FeelCloserError::Input(why) => fail("BadParameter", why.to_string()),
            })?;
        services.memory().closer = Some(reading);
        ctx.set_output("self_closing", reading.self_closing)?;
        ctx.set_output("pull_back_n", reading.pull_back_n)?;
        Ok(())
    })
}

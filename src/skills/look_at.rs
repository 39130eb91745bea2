//! `LookAt`: points the head camera at a point in `odom`, or straight ahead and down when no
//! point is given (the door-search pose, panned by `pan_rad`). With `pan_only` it only turns
//! toward the point and keeps the default tilt (to bring a whole door into view without
//! changing how far down the camera looks).

use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use crate::bt::{LeafContext, LeafFuture};
use crate::robot::interface::frames;

use super::failures::{fail, robot_failure};
use super::run_scope::RunScope;
use super::SkillDef;

/// Head pan limits (rad) of the HSR.
const PAN_LIMITS: [f64; 2] = [-3.84, 1.75];
/// Head tilt limits (rad).
const TILT_LIMITS: [f64; 2] = [-1.57, 0.52];

pub const DEF: SkillDef = SkillDef {
    name: "LookAt",
    ports: &[
        "target",
        "pan_rad",
        "tilt_default_rad",
        "pan_only",
        "settle_s",
    ],
    run,
};

/// Pan and tilt that point the camera at `target` from the base frame's view: pan about the
/// base's z, tilt from the camera's height.
pub fn pan_tilt(target_in_base: &Vector3<f64>, camera_in_base: &Vector3<f64>) -> (f64, f64) {
    let d = target_in_base - camera_in_base;
    let pan = d.y.atan2(d.x);
    let tilt = d.z.atan2(d.x.hypot(d.y));
    (pan, tilt)
}

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let target: Option<[f64; 3]> = ctx.input_opt("target")?;
        let pan_default: f64 = ctx.input("pan_rad")?;
        let tilt_default: f64 = ctx.input("tilt_default_rad")?;
        let settle: f64 = ctx.input("settle_s")?;
        let pan_only: bool = ctx.input("pan_only")?;
        let robot = &services.robot;
        let (pan, tilt) = match target {
            None => (pan_default, tilt_default),
            Some(t) => {
                let base = robot
                    .frames
                    .pose_of(frames::BASE_FOOTPRINT, frames::ODOM)
                    .map_err(robot_failure)?;
                let camera = robot
                    .frames
                    .pose_of(frames::HEAD_RGBD_SENSOR_RGB, frames::BASE_FOOTPRINT)
                    .map_err(robot_failure)?;
                let t_base = base.inverse() * Point3::from(t);
                let (pan, tilt) = pan_tilt(&t_base.coords, &camera.translation.vector);
                (pan, if pan_only { tilt_default } else { tilt })
            }
        };
        let within = |v: f64, [lo, hi]: [f64; 2]| (lo..=hi).contains(&v);
        if !within(pan, PAN_LIMITS) || !within(tilt, TILT_LIMITS) {
            return Err(fail(
                "HeadUnreachable",
                format!("pan {pan:.2} rad, tilt {tilt:.2} rad is outside the head's range"),
            ));
        }
        robot
            .camera
            .point_head(pan, tilt)
            .await
            .map_err(robot_failure)?;
        robot.clock.sleep(settle).await.map_err(robot_failure)?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pan_and_tilt_point_at_the_target() {
        let (pan, tilt) = pan_tilt(&Vector3::new(1.0, 1.0, 1.0), &Vector3::new(0.0, 0.0, 1.0));
        assert!((pan - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert!(tilt.abs() < 1e-12);
        let (_, down) = pan_tilt(&Vector3::new(1.0, 0.0, 0.0), &Vector3::new(0.0, 0.0, 1.0));
        assert!((down + std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }
}

//! Wrist wrench readings moved to the palm frame, relative to a tare taken at rest.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use crate::robot::interface::{frames, Compliance, Robot, RobotError, Wrench};

/// The wrench on the hand expressed at the palm origin in palm axes:
/// `f_h = R f_s`, `τ_h = R τ_s + p × f_h` with `(R, p)` the sensor pose in the palm frame.
pub async fn palm_wrench(robot: &Robot) -> Result<Wrench, RobotError> {
    let w = robot.wrist.wrench().await?;
    let sensor = robot
        .frames
        .pose_of(frames::WRIST_FT_SENSOR, frames::HAND_PALM)?;
    let f = sensor.rotation * w.force;
    let tau = sensor.rotation * w.torque + sensor.translation.vector.cross(&f);
    Ok(Wrench {
        force: f,
        torque: tau,
    })
}

/// The held point under impedance control: palm position plus the deflection the contact
/// force `f_palm` (environment on hand, palm axes) causes at stiffness `k`, `p + R (f ⊘ k)`.
pub fn held_point(palm: &Isometry3<f64>, f_palm: &Vector3<f64>, k: &Compliance) -> Vector3<f64> {
    palm.translation.vector + palm.rotation * f_palm.component_div(&k.linear)
}

/// The held handle's orientation under impedance control: the palm's, turned by the
/// rotational deflection the contact torque `τ_palm` (palm axes) causes at stiffness `k`,
/// `R exp(τ ⊘ k)`. With a firm grip the handle turns the hand with the door; the palm's
/// forward kinematics alone follow the plan.
pub fn held_rotation(
    palm: &Isometry3<f64>,
    tau_palm: &Vector3<f64>,
    k: &Compliance,
) -> UnitQuaternion<f64> {
    palm.rotation * UnitQuaternion::from_scaled_axis(tau_palm.component_div(&k.angular))
}

/// A palm wrench relative to a tare (bias and static load removed). It travels between
/// skills inside a `Hold` port value, so it serialises.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tare {
    force: Vector3<f64>,
    torque: Vector3<f64>,
}

impl Tare {
    /// Reads the current palm wrench as the zero.
    pub async fn take(robot: &Robot) -> Result<Self, RobotError> {
        let w = palm_wrench(robot).await?;
        Ok(Self {
            force: w.force,
            torque: w.torque,
        })
    }

    /// The palm wrench now, minus the tare.
    pub async fn read(&self, robot: &Robot) -> Result<Wrench, RobotError> {
        let w = palm_wrench(robot).await?;
        Ok(Wrench {
            force: w.force - self.force,
            torque: w.torque - self.torque,
        })
    }
}

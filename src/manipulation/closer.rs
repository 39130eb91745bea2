//! Feeling for a door closer. Held still, a door rests anywhere within its friction band:
//! the wrist may read the push that opened it or a little pull, whether or not a closer is
//! fitted. So the hand eases off: it turns soft where it is, which drops its push on the
//! handle to about nothing. A door held only by friction then stays and the wrist reads about
//! zero; a closer that beats the friction swings the door back until the soft hand's
//! deflection holds it, `(k·θ − f)/r` at the handle, a centimetre or two, and the wrist feels
//! that pull. Averaged readings tell the two apart well above the sensor's noise; the hand
//! turns stiff again where the door now is.

use nalgebra::Vector3;

use super::error::ManipulationError;
use super::opening_step::motion_tangent;
use super::wrench::Tare;
use crate::learning::{ArticulationModel, OpenDirection};
use crate::robot::interface::{frames, Compliance, MotionGuard, Robot, RobotError};

/// How the closer is felt for.
#[derive(Debug, Clone, PartialEq)]
pub struct CloserParams {
    /// Pull towards shut (N, at the handle) above which the door closes by itself (default
    /// 1: several times the averaged noise of the HSR's wrist sensor, and about what a
    /// closer needs to beat a door's friction and swing it shut).
    pub threshold_n: f64,
    /// Wrist readings averaged (default 10).
    pub samples: usize,
    /// Robot time between readings (s, default 0.05).
    pub period_s: f64,
    /// Robot time the door gets to settle against the eased hand before the readings (s,
    /// default 0.3).
    pub settle_s: f64,
    /// Linear stiffness of the eased hand (N/m, default 200: a 4 N closer moves the handle
    /// 2 cm, a degree or two of the swing).
    pub eased_stiffness: f64,
}

impl Default for CloserParams {
    fn default() -> Self {
        Self {
            threshold_n: 1.0,
            samples: 10,
            period_s: 0.05,
            settle_s: 0.3,
            eased_stiffness: 200.0,
        }
    }
}

/// What the wrist felt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloserReading {
    /// Mean force pulling the handle back towards shut (N; negative: it leans open).
    pub pull_back_n: f64,
    /// The pull passed the threshold: the door closes by itself once let go.
    pub self_closing: bool,
}

/// Reads the wrist with the hand at rest on the handle and tells whether the door pulls back
/// along `model` against `opens` (a pushed door's closer pushes the hand back).
/// `tare` is the grasp's wrench zero.
pub async fn feel_closer(
    robot: &Robot,
    model: &ArticulationModel,
    opens: OpenDirection,
    tare: &Tare,
    params: &CloserParams,
) -> Result<CloserReading, FeelCloserError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let not_negative = |v: f64| v.is_finite() && v >= 0.0;
    if params.samples == 0
        || !positive(params.threshold_n)
        || !positive(params.eased_stiffness)
        || !not_negative(params.period_s)
        || !not_negative(params.settle_s)
    {
        return Err(ManipulationError::BadParameter(
            "samples, threshold and stiffness must be > 0, the times ≥ 0".into(),
        )
        .into());
    }
    let palm = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
    // The direction the handle moves as the door opens.
    let opening = motion_tangent(
        model,
        &palm.translation.vector,
        &(palm.rotation * opens.in_palm()),
    );
    let eased = Compliance {
        linear: Vector3::repeat(params.eased_stiffness),
        angular: Vector3::repeat(EASED_ANGULAR),
    };
    let guard = MotionGuard::compliant(robot, eased).await?;
    let felt = mean_pull(robot, tare, &palm.rotation, &opening, params).await;
    let stiff = guard.finish().await;
    let pull_back_n = felt?;
    stiff?;
    Ok(CloserReading {
        pull_back_n,
        self_closing: pull_back_n > params.threshold_n,
    })
}

/// Rotational stiffness of the eased hand (N·m/rad): the wrist yields, as when opening.
const EASED_ANGULAR: f64 = 2.0;

/// The mean force (N) pulling the hand against `opening` after the settling time.
async fn mean_pull(
    robot: &Robot,
    tare: &Tare,
    palm: &nalgebra::UnitQuaternion<f64>,
    opening: &Vector3<f64>,
    params: &CloserParams,
) -> Result<f64, RobotError> {
    robot.clock.sleep(params.settle_s).await?;
    let mut sum = 0.0;
    for i in 0..params.samples {
        if i > 0 {
            robot.clock.sleep(params.period_s).await?;
        }
        let f_palm = tare.read(robot).await?.force;
        // Environment on hand: a door pulling shut pulls the hand against its opening.
        sum += -(palm * f_palm).dot(opening);
    }
    Ok(sum / params.samples as f64)
}

/// Why the closer could not be felt for.
#[derive(Debug, thiserror::Error)]
pub enum FeelCloserError {
    #[error(transparent)]
    Input(#[from] ManipulationError),
    #[error(transparent)]
    Robot(#[from] RobotError),
}

//! Feeling for a door closer. Between opening steps the hand is stiff where the handle is:
//! the push that drove the door against its friction is gone. A door held only by friction
//! then rests, and the wrist reads about nothing; a closer that beats the friction pulls the
//! handle back towards shut with the difference, `(k·θ − f)/r` at the handle, and the wrist
//! feels that pull. Averaging a few readings at rest tells the two apart above the sensor's
//! noise.

use nalgebra::Vector3;

use super::error::ManipulationError;
use super::opening_step::motion_tangent;
use super::wrench::Tare;
use crate::learning::ArticulationModel;
use crate::robot::interface::{frames, Robot, RobotError};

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
}

impl Default for CloserParams {
    fn default() -> Self {
        Self {
            threshold_n: 1.0,
            samples: 10,
            period_s: 0.05,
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
/// along `model`. `tare` is the grasp's wrench zero.
pub async fn feel_closer(
    robot: &Robot,
    model: &ArticulationModel,
    tare: &Tare,
    params: &CloserParams,
) -> Result<CloserReading, FeelCloserError> {
    if params.samples == 0
        || !(params.threshold_n.is_finite() && params.threshold_n > 0.0)
        || !(params.period_s.is_finite() && params.period_s >= 0.0)
    {
        return Err(ManipulationError::BadParameter(
            "samples and threshold must be > 0, the period ≥ 0".into(),
        )
        .into());
    }
    let palm = robot.frames.pose_of(frames::HAND_PALM, frames::ODOM)?;
    let pull = palm.rotation * -Vector3::z();
    // The direction the handle moves as the door opens.
    let opening = motion_tangent(model, &palm.translation.vector, &pull);
    let mut sum = 0.0;
    for i in 0..params.samples {
        if i > 0 {
            robot.clock.sleep(params.period_s).await?;
        }
        let f_palm = tare.read(robot).await?.force;
        // Environment on hand: a door pulling shut pulls the hand against its opening.
        sum += -(palm.rotation * f_palm).dot(&opening);
    }
    let pull_back_n = sum / params.samples as f64;
    Ok(CloserReading {
        pull_back_n,
        self_closing: pull_back_n > params.threshold_n,
    })
}

/// Why the closer could not be felt for.
#[derive(Debug, thiserror::Error)]
pub enum FeelCloserError {
    #[error(transparent)]
    Input(#[from] ManipulationError),
    #[error(transparent)]
    Robot(#[from] RobotError),
}

//! CBiRRT's constrained extension (Berenson et al. 2009, `ConstrainedExtend`): from `q_near`
//! toward `q_target` in joint-space steps of at most `step_size`,
//! `q_s ← q_old + min(1, step_size / ‖q_target − q_old‖) (q_target − q_old)`, each step
//! projected onto the path constraint when there is one. A step is kept when the projection
//! converges, it stays within the joint limits, it brings `q_s` closer to the target, it
//! changes no variable by more than the continuity bound (projection may jump to another
//! branch of the manifold) and the validity check passes at `q_s` and at configurations every
//! `collision_resolution` along the step; the first rejected step ends the extension.
//! Distances are Euclidean over the chain variables (metres and radians together).

use super::error::ManipulationError;
use super::projection::Projector;
use super::tsr::Tsr;

/// Settings of one extension.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtendParams {
    /// Largest joint-space step (norm over the chain variables, default 0.1).
    pub step_size: f64,
    /// Largest change of any one variable over a step (continuity bound, default 0.3).
    pub max_joint_step: f64,
    /// Largest change of any one variable between validity checks along a step
    /// (default 0.05).
    pub collision_resolution: f64,
    /// The target counts as reached within this joint-space distance (default 1e-3).
    pub reach_tolerance: f64,
}

impl Default for ExtendParams {
    fn default() -> Self {
        Self {
            step_size: 0.1,
            max_joint_step: 0.3,
            collision_resolution: 0.05,
            reach_tolerance: 1e-3,
        }
    }
}

impl ExtendParams {
    pub(crate) fn check(&self) -> Result<(), ManipulationError> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if positive(self.step_size)
            && positive(self.max_joint_step)
            && positive(self.collision_resolution)
            && positive(self.reach_tolerance)
            && self.reach_tolerance < self.step_size
        {
            Ok(())
        } else {
            Err(ManipulationError::BadParameter(
                "step_size, max_joint_step, collision_resolution and reach_tolerance must be > 0, \
                 reach_tolerance < step_size"
                    .into(),
            ))
        }
    }
}

/// How an extension ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Extension {
    /// The target was reached (the last accepted step is within the reach tolerance).
    Reached,
    /// At least one step was accepted before a step was rejected.
    Advanced,
    /// The first step was rejected.
    Trapped,
}

/// Euclidean joint-space distance.
pub fn joint_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The extension's scratch buffers, reused across calls (no allocation per step).
#[derive(Debug, Clone, Default)]
pub(crate) struct Extender {
    q_old: Vec<f64>,
    q_s: Vec<f64>,
    q_mid: Vec<f64>,
}

impl Extender {
    /// Extends from `from` toward `target`; `on_step` receives every accepted configuration
    /// in order. `is_free` is the caller's validity check.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn extend(
        &mut self,
        projector: &mut Projector,
        constraint: Option<&Tsr>,
        params: &ExtendParams,
        from: &[f64],
        target: &[f64],
        is_free: &mut dyn FnMut(&[f64]) -> bool,
        on_step: &mut dyn FnMut(&[f64]),
    ) -> Result<Extension, ManipulationError> {
        self.q_old.clear();
        self.q_old.extend_from_slice(from);
        let initial = joint_distance(target, from);
        // Each accepted step makes progress; the cap guards against vanishing progress.
        let max_steps = 10 * (initial / params.step_size).ceil() as usize + 10;
        let mut accepted = 0;
        loop {
            let d = joint_distance(target, &self.q_old);
            if d <= params.reach_tolerance {
                return Ok(Extension::Reached);
            }
            if accepted >= max_steps {
                break;
            }
            let s = (params.step_size / d).min(1.0);
            self.q_s.clear();
            self.q_s.extend(
                self.q_old
                    .iter()
                    .zip(target)
                    .map(|(old, t)| old + (t - old) * s),
            );
            if let Some(tsr) = constraint {
                if !projector.project(tsr, &mut self.q_s)?.converged {
                    break;
                }
            }
            if !projector.chain().within_limits(&self.q_s, 1e-9)
                || joint_distance(target, &self.q_s) >= d
            {
                break;
            }
            let largest = self
                .q_s
                .iter()
                .zip(&self.q_old)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if largest > params.max_joint_step || !self.segment_is_free(params, largest, is_free) {
                break;
            }
            on_step(&self.q_s);
            accepted += 1;
            std::mem::swap(&mut self.q_old, &mut self.q_s);
        }
        Ok(if accepted == 0 {
            Extension::Trapped
        } else {
            Extension::Advanced
        })
    }

    /// Checks `q_s` and the configurations every `collision_resolution` from `q_old` to it.
    fn segment_is_free(
        &mut self,
        params: &ExtendParams,
        largest: f64,
        is_free: &mut dyn FnMut(&[f64]) -> bool,
    ) -> bool {
        let n = ((largest / params.collision_resolution).ceil() as usize).max(1);
        for k in 1..n {
            let s = k as f64 / n as f64;
            self.q_mid.clear();
            self.q_mid.extend(
                self.q_old
                    .iter()
                    .zip(&self.q_s)
                    .map(|(a, b)| a + (b - a) * s),
            );
            if !is_free(&self.q_mid) {
                return false;
            }
        }
        is_free(&self.q_s)
    }
}

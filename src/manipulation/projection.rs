//! Projection of a configuration onto a TSR's constraint manifold, as CBiRRT does: iterate
//! `q ← clamp(q + W Jᵀ (J W Jᵀ + λ² I)⁻¹ e)` until the TSR distance `‖Δx‖` vanishes, where
//! `e = [p* − p; log(R* Rᵀ)]` is the error from the end effector to the pose the TSR
//! displacement points at (`T0_w · Tw(dʷ − Δx) · Tw_e`, the closest pose of the region in
//! displacement coordinates), `J` the geometric Jacobian of the chain and `W` the joint
//! mobilities (0 keeps a joint still, e.g. the base while the arm can reach).

use nalgebra::{Matrix6, Matrix6xX, Vector6};

use super::error::ManipulationError;
use super::tsr::Tsr;
use crate::geometry::pose_error;
use crate::robot::jacobian::chain_jacobian;
use crate::robot::KinematicChain;

/// Settings of the projection.
#[derive(Debug, Clone, PartialEq)]
pub struct ProjectionOptions {
    /// Iterations before giving up (default 100).
    pub max_iterations: usize,
    /// Converged when the TSR distance is below this (default 1e-5).
    pub tolerance: f64,
    /// Damping `λ` of the pseudo-inverse (default 0.05).
    pub damping: f64,
    /// Largest joint step per iteration, norm of `dq` (default 0.2).
    pub max_step: f64,
    /// Mobility of each chain variable; empty means all 1.
    pub joint_weights: Vec<f64>,
}

impl Default for ProjectionOptions {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            tolerance: 1e-5,
            damping: 0.05,
            max_step: 0.2,
            joint_weights: Vec::new(),
        }
    }
}

/// The outcome of a projection.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    /// Whether the distance fell below the tolerance.
    pub converged: bool,
    /// TSR distance at the returned configuration.
    pub distance: f64,
    pub iterations: usize,
}

/// Reusable buffers for projecting onto TSRs over one chain (no allocation per iteration).
#[derive(Debug, Clone)]
pub struct Projector {
    chain: KinematicChain,
    options: ProjectionOptions,
    jacobian: Matrix6xX<f64>,
    weighted: Matrix6xX<f64>,
}

impl Projector {
    pub fn new(
        chain: KinematicChain,
        options: ProjectionOptions,
    ) -> Result<Self, ManipulationError> {
        let n = chain.dof();
        if !options.joint_weights.is_empty() && options.joint_weights.len() != n {
            return Err(ManipulationError::BadParameter(format!(
                "{} joint weights for {n} chain variables",
                options.joint_weights.len()
            )));
        }
        if options
            .joint_weights
            .iter()
            .any(|w| !w.is_finite() || *w < 0.0)
        {
            return Err(ManipulationError::BadParameter(
                "joint weights must be finite and ≥ 0".into(),
            ));
        }
        if !(options.tolerance > 0.0 && options.damping >= 0.0 && options.max_step > 0.0) {
            return Err(ManipulationError::BadParameter(
                "tolerance and max_step must be > 0, damping ≥ 0".into(),
            ));
        }
        Ok(Self {
            chain,
            options,
            jacobian: Matrix6xX::zeros(n),
            weighted: Matrix6xX::zeros(n),
        })
    }

    pub fn chain(&self) -> &KinematicChain {
        &self.chain
    }

    pub fn options(&self) -> &ProjectionOptions {
        &self.options
    }

    /// Replaces the joint mobilities (same length rules as [`ProjectionOptions`]).
    pub fn set_joint_weights(&mut self, weights: &[f64]) -> Result<(), ManipulationError> {
        if !weights.is_empty() && weights.len() != self.chain.dof() {
            return Err(ManipulationError::BadParameter("joint weight count".into()));
        }
        self.options.joint_weights.clear();
        self.options.joint_weights.extend_from_slice(weights);
        Ok(())
    }

    /// Moves `q` (chain variables) onto `tsr`, in place.
    pub fn project(&mut self, tsr: &Tsr, q: &mut [f64]) -> Result<Projection, ManipulationError> {
        self.chain.check(q)?;
        let n = self.chain.dof();
        let lambda2 = self.options.damping * self.options.damping;
        let mut distance = f64::INFINITY;
        for iteration in 0..=self.options.max_iterations {
            let pose = chain_jacobian(&self.chain, q, &mut self.jacobian)?;
            distance = tsr.distance(&pose);
            if distance < self.options.tolerance {
                return Ok(Projection {
                    converged: true,
                    distance,
                    iterations: iteration,
                });
            }
            if iteration == self.options.max_iterations {
                break;
            }
            let e: Vector6<f64> = pose_error(&pose, &tsr.nearest_pose(&pose));
            for j in 0..n {
                let w = self.options.joint_weights.get(j).copied().unwrap_or(1.0);
                let col = self.jacobian.column(j) * w;
                self.weighted.set_column(j, &col);
            }
            let a: Matrix6<f64> =
                &self.weighted * self.jacobian.transpose() + Matrix6::identity() * lambda2;
            let Some(y) = a.lu().solve(&e) else {
                break;
            };
            // dq = W Jᵀ y, scaled to the step limit.
            let mut norm2 = 0.0;
            for j in 0..n {
                let v = self.weighted.column(j).dot(&y);
                norm2 += v * v;
            }
            let scale = (self.options.max_step / norm2.sqrt().max(1e-300)).min(1.0);
            for (j, qj) in q.iter_mut().enumerate() {
                let v = self.weighted.column(j).dot(&y) * scale;
                *qj += v;
                if !self.chain.continuous[j] {
                    *qj = qj.clamp(self.chain.lower[j], self.chain.upper[j]);
                }
            }
        }
        Ok(Projection {
            converged: false,
            distance,
            iterations: self.options.max_iterations,
        })
    }
}

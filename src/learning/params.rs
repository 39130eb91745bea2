//! Fitting parameters, with the defaults `config/learning.yaml` documents.

use serde::{Deserialize, Serialize};

use super::models::ModelKind;
use super::LearningError;

/// Which parameter count `k` the BIC uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ParameterCount {
    /// Free parameters: rigid 3, prismatic 4, revolute 6
    /// ([`ModelKind::intrinsic_parameter_count`]).
    Intrinsic,
    /// The thesis' count of vector components: rigid 3, prismatic 6, revolute 7
    /// ([`ModelKind::parameter_count`]).
    Thesis,
}

/// Parameters of MLESAC + EM fitting and of the observation model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FitParams {
    /// Standard deviation σ of the Gaussian observation noise, metres (eq. 6.4).
    pub sigma: f64,
    /// Standard deviation of the handle's orientation noise, radians per axis of
    /// the rotation vector; used when the observations carry orientations.
    pub sigma_rotation: f64,
    /// Largest error an outlier can have, metres: outliers are uniform in a cube of
    /// side `2 e_max` (eq. 6.5 in three dimensions), density `1 / (2 e_max)³`.
    pub e_max: f64,
    /// Upper bound on MLESAC hypotheses per model.
    pub max_hypotheses: usize,
    /// Lower bound on MLESAC hypotheses per model (noise makes single samples poor).
    pub min_hypotheses: usize,
    /// Probability that at least one minimal sample is outlier-free (stops sampling early).
    pub confidence: f64,
    /// Upper bound on EM iterations for the mixing coefficient γ.
    pub em_iterations: usize,
    /// EM stops once γ changes by less than this.
    pub em_tolerance: f64,
    /// Rounds of (weighted least squares, EM) after MLESAC.
    pub refine_rounds: usize,
    /// Levenberg–Marquardt iterations per refinement round (revolute model).
    pub lm_iterations: usize,
    /// Largest revolute radius, metres. Household hinge-to-handle radii are under
    /// about 1.2 m; without a bound a slightly bowed drawer trajectory is explained
    /// by a circle of many metres that wins the BIC by a few nats.
    pub max_radius: f64,
    /// The parameter count `k` of the BIC.
    pub parameter_count: ParameterCount,
    /// Seed of the hypothesis sampler (fits are deterministic given the seed).
    pub seed: u64,
}

impl Default for FitParams {
    fn default() -> Self {
        FitParams {
            sigma: 0.005,
            sigma_rotation: 0.035,
            e_max: 0.5,
            max_hypotheses: 24,
            min_hypotheses: 8,
            confidence: 0.99,
            em_iterations: 20,
            em_tolerance: 1e-4,
            refine_rounds: 3,
            lm_iterations: 15,
            max_radius: 1.2,
            parameter_count: ParameterCount::Intrinsic,
            seed: 7,
        }
    }
}

impl FitParams {
    /// `k` of a model kind in the BIC.
    /// The travelled ranges of moving models are counted apart
    /// ([`super::selection::range_penalty`]).
    pub fn bic_parameters(&self, kind: ModelKind) -> usize {
        match self.parameter_count {
            ParameterCount::Intrinsic => kind.intrinsic_parameter_count(),
            ParameterCount::Thesis => kind.parameter_count(),
        }
    }

    /// Checks every parameter's domain.
    pub fn validate(&self) -> Result<(), LearningError> {
        let bad = |name, why| Err(LearningError::InvalidParameter { name, why });
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return bad("sigma", "must be finite and > 0");
        }
        if !(self.sigma_rotation.is_finite() && self.sigma_rotation > 0.0) {
            return bad("sigma_rotation", "must be finite and > 0");
        }
        if !(self.e_max.is_finite() && self.e_max > self.sigma) {
            return bad("e_max", "must be finite and > sigma");
        }
        if self.max_hypotheses == 0 || self.min_hypotheses > self.max_hypotheses {
            return bad("max_hypotheses", "must be ≥ 1 and ≥ min_hypotheses");
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            return bad("confidence", "must be in (0, 1)");
        }
        if !(self.em_tolerance.is_finite() && self.em_tolerance > 0.0) {
            return bad("em_tolerance", "must be finite and > 0");
        }
        if !(self.max_radius.is_finite() && self.max_radius > 0.0) {
            return bad("max_radius", "must be finite and > 0");
        }
        Ok(())
    }
}

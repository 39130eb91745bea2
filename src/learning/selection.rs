//! Model selection (thesis 6.5): every candidate is fitted, scored by the BIC
//! (eq. 6.8), and given a posterior from the ΔBIC values.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::mlesac::{check_finite, fit_model_to_poses, ModelFit};
use super::models::{ArticulationModel, ModelKind};
use super::params::FitParams;
use super::LearningError;

/// `BIC = −2 log L̂ + k log N` (eq. 6.8).
pub fn bic(log_likelihood: f64, parameter_count: usize, observations: usize) -> f64 {
    -2.0 * log_likelihood + parameter_count as f64 * (observations.max(1) as f64).ln()
}

/// The BIC penalty of the travelled ranges of a moving model: two parameters per
/// stretch (opening), each informed only by that stretch's `nₖ` observations, so
/// `Σₖ 2 log nₖ`. A trajectory merged from several openings pays the same for its
/// ranges as the openings fitted apart, and the merge decision (eq. 6.11) turns on
/// the shared geometry alone.
pub fn range_penalty(stretch_observations: &[usize]) -> f64 {
    stretch_observations
        .iter()
        .map(|&n| 2.0 * (n.max(1) as f64).ln())
        .sum()
}

/// Posteriors under equal model priors (end of 6.5):
/// `pᵢ = exp(−½ ΔBICᵢ) / Σⱼ exp(−½ ΔBICⱼ)`, `ΔBICᵢ = BICᵢ − BIC_min`.
pub fn posteriors_from_bic(bics: &[f64]) -> Vec<f64> {
    let min = bics.iter().copied().fold(f64::INFINITY, f64::min);
    let weights: Vec<f64> = bics.iter().map(|b| (-0.5 * (b - min)).exp()).collect();
    let total: f64 = weights.iter().sum();
    weights.iter().map(|w| w / total).collect()
}

/// Below this posterior the selected model is not decided: the data fit another candidate
/// nearly as well (a short arc and its chord from positions alone), and the learner says so.
pub const DECIDED_POSTERIOR: f64 = 0.9;

/// One fitted candidate with its BIC and posterior.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub fit: ModelFit,
    pub bic: f64,
    pub posterior: f64,
}

impl Candidate {
    pub fn kind(&self) -> ModelKind {
        self.fit.model.kind()
    }
}

/// The outcome of fitting all candidates to one trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Selection {
    /// The kind with the lowest BIC.
    pub best: ModelKind,
    /// Every candidate that could be fitted, in [`ModelKind::ALL`] order.
    pub candidates: Vec<Candidate>,
    /// Number of observations.
    pub observations: usize,
}

impl Selection {
    /// The candidate of a kind, if it could be fitted.
    pub fn candidate(&self, kind: ModelKind) -> Option<&Candidate> {
        self.candidates.iter().find(|c| c.kind() == kind)
    }

    /// The selected candidate.
    pub fn best_candidate(&self) -> &Candidate {
        self.candidate(self.best)
            .expect("a selection always holds its best candidate")
    }

    /// Posterior of a kind (0 when it could not be fitted).
    pub fn posterior(&self, kind: ModelKind) -> f64 {
        self.candidate(kind).map_or(0.0, |c| c.posterior)
    }

    /// BIC of the selected model.
    pub fn best_bic(&self) -> f64 {
        self.best_candidate().bic
    }

    /// True when the data cannot decide: the selected model's posterior is below
    /// [`DECIDED_POSTERIOR`], so another candidate explains them nearly as well.
    pub fn is_ambiguous(&self) -> bool {
        self.best_candidate().posterior < DECIDED_POSTERIOR
    }

    /// This selection's fits with `kinds`' posteriors and choice: the kind decided by other
    /// evidence (the handle's orientation), the parameters by these fits (its positions).
    /// `None` when this selection has no fit of the kind `kinds` chose.
    pub fn with_kind_posteriors_of(&self, kinds: &Selection) -> Option<Selection> {
        self.candidate(kinds.best)?;
        let mut out = self.clone();
        for c in &mut out.candidates {
            c.posterior = kinds.posterior(c.kind());
        }
        out.best = kinds.best;
        Some(out)
    }

    /// The most probable moving candidate other than the selected one, when the selection
    /// is ambiguous: the hypothesis the data could not rule out.
    pub fn runner_up(&self) -> Option<&Candidate> {
        self.candidates
            .iter()
            .filter(|c| c.kind() != self.best)
            .max_by(|a, b| a.posterior.total_cmp(&b.posterior))
    }

    /// The fitted models, e.g. to warm-start the next incremental fit.
    pub fn models(&self) -> Vec<ArticulationModel> {
        self.candidates.iter().map(|c| c.fit.model).collect()
    }
}

/// Fits every candidate kind and selects by BIC.
pub fn learn(points: &[Vector3<f64>], params: &FitParams) -> Result<Selection, LearningError> {
    learn_with_seeds(points, params, &[])
}

/// As [`learn`], with extra hypotheses (a previous fit, a prior) tried first.
///
/// Kinds that cannot be fitted (too few or degenerate observations) are left
/// out; bad input (NaN, bad parameters) and an empty trajectory are errors.
pub fn learn_with_seeds(
    points: &[Vector3<f64>],
    params: &FitParams,
    seeds: &[ArticulationModel],
) -> Result<Selection, LearningError> {
    learn_poses(points, None, params, seeds)
}

/// As [`learn_with_seeds`], with the handle's orientation at every observation
/// (`None` fits positions only). Orientations tell a short arc from its chord,
/// which positions within the noise cannot.
pub fn learn_poses(
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    params: &FitParams,
    seeds: &[ArticulationModel],
) -> Result<Selection, LearningError> {
    learn_openings(points, orientations, &[0], params, seeds)
}

/// As [`learn_poses`], for the observations of several openings of one door in
/// sequence, opening `k` starting at index `opening_starts[k]`: they share the
/// model, each has its own travelled range (a merged experience, Algorithm 6.2).
pub fn learn_openings(
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    opening_starts: &[usize],
    params: &FitParams,
    seeds: &[ArticulationModel],
) -> Result<Selection, LearningError> {
    params.validate()?;
    check_finite(points)?;
    if points.is_empty() {
        return Err(LearningError::TooFewObservations {
            model: "any model",
            needed: 1,
            got: 0,
        });
    }
    let mut fits = Vec::with_capacity(ModelKind::ALL.len());
    for kind in ModelKind::ALL {
        match fit_model_to_poses(kind, points, orientations, opening_starts, params, seeds) {
            Ok(fit) => fits.push(fit),
            Err(LearningError::TooFewObservations { .. } | LearningError::Degenerate { .. }) => {}
            Err(other) => return Err(other),
        }
    }
    let n = points.len();
    let bics: Vec<f64> = fits
        .iter()
        .map(|f| {
            // A reference orientation (3 parameters) when poses are fitted.
            let k = params.bic_parameters(f.model.kind()) + 3 * usize::from(orientations.is_some());
            bic(f.log_likelihood, k, n) + range_penalty(&f.stretch_observations)
        })
        .collect();
    let posts = posteriors_from_bic(&bics);
    let candidates: Vec<Candidate> = fits
        .into_iter()
        .zip(bics.iter().zip(&posts))
        .map(|(fit, (&bic, &posterior))| Candidate {
            fit,
            bic,
            posterior,
        })
        .collect();
    let best = candidates
        .iter()
        .min_by(|a, b| a.bic.total_cmp(&b.bic))
        .map(|c| c.kind())
        .expect("the rigid model fits any non-empty trajectory");
    Ok(Selection {
        best,
        candidates,
        observations: n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn posteriors_sum_to_one_and_favour_low_bic() {
        let p = posteriors_from_bic(&[10.0, 12.0, 40.0]);
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(p[0] > p[1] && p[1] > p[2]);
        assert!((p[0] / p[1] - 1.0f64.exp()).abs() < 1e-9);
    }

    #[test]
    fn kinds_from_one_selection_parameters_from_another() {
        use crate::learning::synthetic::{observe, Observation};
        use rand::SeedableRng;
        let door = ArticulationModel::Revolute {
            center: Vector3::new(1.0, 0.0, 1.0),
            axis: Vector3::z(),
            radius: 0.6,
            reference: Vector3::x(),
        };
        let obs = Observation {
            count: 40,
            sigma: 0.002,
            outlier_ratio: 0.0,
            outlier_extent: 0.0,
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let pts = observe(&door, 1.0, &obs, &mut rng);
        let params = FitParams::default();
        let positions = learn(&pts, &params).unwrap();
        let mut kinds = positions.clone();
        kinds.best = ModelKind::Prismatic;
        for c in &mut kinds.candidates {
            c.posterior = if c.kind() == ModelKind::Prismatic {
                0.8
            } else {
                0.1
            };
        }
        let mixed = positions.with_kind_posteriors_of(&kinds).unwrap();
        assert_eq!(mixed.best, ModelKind::Prismatic);
        assert_eq!(mixed.posterior(ModelKind::Prismatic), 0.8);
        assert_eq!(
            mixed.candidate(ModelKind::Revolute).unwrap().fit.model,
            positions.candidate(ModelKind::Revolute).unwrap().fit.model
        );
    }

    #[test]
    fn empty_trajectory_is_an_error() {
        assert!(learn(&[], &FitParams::default()).is_err());
    }

    #[test]
    fn static_handle_is_rigid() {
        use crate::learning::synthetic::{observe, Observation};
        use rand::SeedableRng;
        let model = ArticulationModel::Rigid {
            position: Vector3::new(0.5, 0.2, 0.9),
        };
        let obs = Observation {
            count: 30,
            sigma: 0.005,
            outlier_ratio: 0.0,
            outlier_extent: 0.0,
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let pts = observe(&model, 0.0, &obs, &mut rng);
        let sel = learn(&pts, &FitParams::default()).unwrap();
        assert_eq!(sel.best, ModelKind::Rigid);
    }
}

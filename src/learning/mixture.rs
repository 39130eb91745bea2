//! The MLESAC observation model (thesis eq. 6.3–6.5): a Gaussian for inliers,
//! a uniform for outliers, mixed by γ, with γ estimated by EM.

use super::models::ModelKind;
use super::params::FitParams;

/// γ is kept inside `[GAMMA_FLOOR, 1 − GAMMA_FLOOR]` so the log-likelihood stays finite.
const GAMMA_FLOOR: f64 = 1e-6;

/// Result of EM on one hypothesis' residuals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MixtureFit {
    /// Inlier mixing coefficient γ (the outlier ratio is `1 − γ`).
    pub gamma: f64,
    /// `L = Σᵢ log(γ pᵢ + (1 − γ) p_o)`.
    pub log_likelihood: f64,
}

/// `log` of the inlier density's normalisation for a model kind, in ℝ³:
/// rigid `N₃(e; σ)` → `−(3/2) log(2πσ²)`; one degree of freedom
/// `(1/L) N₂(e; σ)` → `−log(2πσ²) − log L` (see [`FitParams::nominal_travel`]).
pub fn log_inlier_normaliser(kind: ModelKind, params: &FitParams) -> f64 {
    let log_two_pi_var = (std::f64::consts::TAU * params.sigma * params.sigma).ln();
    match kind.dof() {
        0 => -1.5 * log_two_pi_var,
        _ => -log_two_pi_var - params.nominal_travel.ln(),
    }
}

/// Outlier density `p_o = 1 / (2 e_max)³` (eq. 6.5 in three dimensions).
pub fn outlier_density(params: &FitParams) -> f64 {
    (2.0 * params.e_max).powi(-3)
}

/// EM for γ over residuals `eᵢ` (thesis 6.4), then the mixture log-likelihood.
///
/// `pᵢ = exp(log Z⁻¹ − eᵢ²/2σ²)`; E-step `zᵢ = γ pᵢ / (γ pᵢ + (1 − γ) p_o)`;
/// M-step `γ = (1/n) Σ zᵢ`; from γ = ½ until |Δγ| < `em_tolerance` or `em_iterations`.
/// `inlier_density` is scratch (resized, not reallocated once large enough);
/// `weights`, when given, receives the final `zᵢ`.
pub fn fit_mixture(
    residuals: &[f64],
    kind: ModelKind,
    params: &FitParams,
    inlier_density: &mut Vec<f64>,
    weights: Option<&mut Vec<f64>>,
) -> MixtureFit {
    let n = residuals.len();
    let log_norm = log_inlier_normaliser(kind, params);
    let inv_two_var = 0.5 / (params.sigma * params.sigma);
    let p_o = outlier_density(params);
    inlier_density.clear();
    // Beyond 40 σ² the inlier density is below e⁻⁴⁰ of its peak: zero, without exp.
    inlier_density.extend(residuals.iter().map(|e| {
        let x = e * e * inv_two_var;
        if x > 40.0 {
            0.0
        } else {
            (log_norm - x).exp()
        }
    }));
    let mut gamma = 0.5;
    if n > 0 {
        for _ in 0..params.em_iterations.max(1) {
            let sum: f64 = inlier_density
                .iter()
                .map(|&p| {
                    let a = gamma * p;
                    a / (a + (1.0 - gamma) * p_o)
                })
                .sum();
            let next = (sum / n as f64).clamp(GAMMA_FLOOR, 1.0 - GAMMA_FLOOR);
            let done = (next - gamma).abs() < params.em_tolerance;
            gamma = next;
            if done {
                break;
            }
        }
    }
    let log_likelihood = inlier_density
        .iter()
        .map(|&p| (gamma * p + (1.0 - gamma) * p_o).ln())
        .sum();
    if let Some(w) = weights {
        w.clear();
        w.extend(inlier_density.iter().map(|&p| {
            let a = gamma * p;
            a / (a + (1.0 - gamma) * p_o)
        }));
    }
    MixtureFit {
        gamma,
        log_likelihood,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn em_recovers_the_inlier_fraction() {
        let params = FitParams::default();
        // 80 residuals of a 2-D Gaussian-ish size, 20 far away.
        let mut residuals: Vec<f64> = (0..80).map(|i| 0.004 * ((i % 5) as f64) / 4.0).collect();
        residuals.extend((0..20).map(|i| 0.1 + 0.01 * i as f64));
        let mut scratch = Vec::new();
        let mut w = Vec::new();
        let fit = fit_mixture(
            &residuals,
            ModelKind::Prismatic,
            &params,
            &mut scratch,
            Some(&mut w),
        );
        assert!((fit.gamma - 0.8).abs() < 0.01, "gamma {}", fit.gamma);
        assert!(w[0] > 0.99 && w[99] < 0.01);
        assert!(fit.log_likelihood.is_finite());
    }

    #[test]
    fn all_outliers_keep_a_finite_likelihood() {
        let params = FitParams::default();
        let residuals = vec![10.0; 10];
        let fit = fit_mixture(&residuals, ModelKind::Rigid, &params, &mut Vec::new(), None);
        assert!(fit.log_likelihood.is_finite());
        assert!(fit.gamma < 1e-3);
    }
}

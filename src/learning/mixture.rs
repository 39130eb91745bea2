//! The MLESAC observation model (thesis eq. 6.3–6.5): a Gaussian for inliers,
//! a uniform for outliers, mixed by γ, with γ estimated by EM.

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

/// `log` of the normalisation of an isotropic Gaussian in `dim` dimensions:
/// `−(dim/2) log(2πσ²)`.
pub fn log_gaussian_normaliser(dim: u32, sigma: f64) -> f64 {
    -0.5 * f64::from(dim) * (std::f64::consts::TAU * sigma * sigma).ln()
}

/// `Φ(a) − Φ(b)` for `a ≥ b`, accurate in both tails (through `erfc`).
fn normal_cdf_difference(a: f64, b: f64) -> f64 {
    let tail = |x: f64| 0.5 * libm::erfc(x / std::f64::consts::SQRT_2);
    if b > 0.0 {
        tail(b) - tail(a)
    } else if a < 0.0 {
        tail(-a) - tail(-b)
    } else {
        1.0 - tail(a) - tail(-b)
    }
}

/// Log-density at offset `t` of a position uniform on `[−h, h]` observed with
/// Gaussian noise σ: `log((Φ((t + h)/σ) − Φ((t − h)/σ)) / 2h)`; a Gaussian as `h → 0`.
pub fn log_uniform_blurred(t: f64, h: f64, sigma: f64) -> f64 {
    if h < 1e-6 * sigma {
        return log_gaussian_normaliser(1, sigma) - 0.5 * t * t / (sigma * sigma);
    }
    let p = normal_cdf_difference((t + h) / sigma, (t - h) / sigma);
    if p > 1e-300 {
        (p / (2.0 * h)).ln()
    } else {
        // Far outside the stretch: the Gaussian tail of the nearer end.
        let d = t.abs() - h;
        log_gaussian_normaliser(1, sigma) - 0.5 * d * d / (sigma * sigma) - (2.0 * h / sigma).ln()
    }
}

/// EM for γ (thesis 6.4) given each observation's inlier log-density `log pᵢ` and
/// the outlier log-density `log p_o`, then the mixture log-likelihood.
///
/// E-step `zᵢ = γ pᵢ / (γ pᵢ + (1 − γ) p_o)`; M-step `γ = (1/n) Σ zᵢ`; from γ = ½
/// until |Δγ| < `em_tolerance` or `em_iterations`. Densities are taken relative to
/// `p_o` so nothing overflows. `ratio` is scratch (resized, not reallocated once
/// large enough); `weights`, when given, receives the final `zᵢ`.
pub fn fit_mixture_log(
    log_inlier: &[f64],
    log_outlier: f64,
    params: &FitParams,
    ratio: &mut Vec<f64>,
    weights: Option<&mut Vec<f64>>,
) -> MixtureFit {
    let n = log_inlier.len();
    ratio.clear();
    // pᵢ / p_o; below e⁻⁴⁰ it is zero, without exp.
    ratio.extend(log_inlier.iter().map(|&l| {
        let x = l - log_outlier;
        if x < -40.0 {
            0.0
        } else {
            x.min(700.0).exp()
        }
    }));
    let mut gamma = 0.5;
    if n > 0 {
        for _ in 0..params.em_iterations.max(1) {
            let sum: f64 = ratio
                .iter()
                .map(|&r| {
                    let a = gamma * r;
                    a / (a + (1.0 - gamma))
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
    let log_likelihood = log_inlier
        .iter()
        .zip(ratio.iter())
        .map(|(&l, &r)| {
            let x = l - log_outlier;
            if x > 30.0 {
                // log(γ p + (1−γ) p_o) = log p + log(γ + (1−γ)/r), r huge.
                l + (gamma + (1.0 - gamma) * (-x).exp()).ln()
            } else {
                log_outlier + (gamma * r + (1.0 - gamma)).ln()
            }
        })
        .sum();
    if let Some(w) = weights {
        w.clear();
        w.extend(ratio.iter().map(|&r| {
            let a = gamma * r;
            a / (a + (1.0 - gamma))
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

    fn gaussian_2d(e: f64, sigma: f64) -> f64 {
        log_gaussian_normaliser(2, sigma) - 0.5 * e * e / (sigma * sigma)
    }

    #[test]
    fn em_recovers_the_inlier_fraction() {
        let params = FitParams::default();
        // 80 residuals of a 2-D Gaussian-ish size, 20 far away.
        let mut log_p: Vec<f64> = (0..80)
            .map(|i| gaussian_2d(0.004 * ((i % 5) as f64) / 4.0, params.sigma))
            .collect();
        log_p.extend((0..20).map(|i| gaussian_2d(0.1 + 0.01 * i as f64, params.sigma)));
        let log_outlier = -3.0 * (2.0 * params.e_max).ln();
        let mut w = Vec::new();
        let fit = fit_mixture_log(&log_p, log_outlier, &params, &mut Vec::new(), Some(&mut w));
        assert!((fit.gamma - 0.8).abs() < 0.01, "gamma {}", fit.gamma);
        assert!(w[0] > 0.99 && w[99] < 0.01);
        assert!(fit.log_likelihood.is_finite());
    }

    #[test]
    fn all_outliers_keep_a_finite_likelihood() {
        let params = FitParams::default();
        let log_p = vec![gaussian_2d(10.0, params.sigma); 10];
        let fit = fit_mixture_log(&log_p, -3.0, &params, &mut Vec::new(), None);
        assert!(fit.log_likelihood.is_finite());
        assert!(fit.gamma < 1e-3);
    }

    #[test]
    fn the_blurred_uniform_is_a_density_and_tends_to_the_gaussian() {
        let (h, sigma) = (0.05, 0.01);
        let step = 1e-4;
        let total: f64 = (-2000..2000)
            .map(|i| log_uniform_blurred(i as f64 * step, h, sigma).exp() * step)
            .sum();
        assert!((total - 1.0).abs() < 1e-6, "integral {total}");
        // Inside the stretch it is ~1/2h; far outside it stays finite.
        assert!((log_uniform_blurred(0.0, h, sigma) - (1.0 / (2.0 * h)).ln()).abs() < 1e-3);
        assert!(log_uniform_blurred(5.0, h, sigma).is_finite());
        let g = log_gaussian_normaliser(1, sigma) - 0.5 * (0.003f64 / sigma).powi(2);
        assert!((log_uniform_blurred(0.003, 1e-12, sigma) - g).abs() < 1e-9);
    }
}

//! RANSAC plane fitting (thesis 4.2.2) with the adaptive iteration count of eq. 4.2 and a
//! least-squares refit on the consensus set.
//!
//! Each iteration draws three distinct, non-collinear points, builds the plane through them
//! and counts the points within `δ` of it. With `ε = 1 − |best CS| / N` the outlier ratio seen
//! so far and `s = 3`, the number of iterations needed to pick one all-inlier sample with
//! probability `p` is `k = log(1 − p) / log(1 − (1 − ε)^s)` (eq. 4.2); the loop stops when it
//! has run `k` times (or `max_iterations`). The best consensus set is then refitted by least
//! squares and the inliers recomputed against the refined plane.

use nalgebra::Point3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::error::{PerceptionError, Result};
use super::plane::Plane;

/// RANSAC parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RansacParams {
    /// Inlier threshold `δ` on the point-to-plane distance (metres).
    pub distance_threshold: f64,
    /// Desired probability `p` of drawing at least one all-inlier sample.
    pub probability: f64,
    /// Hard cap on iterations.
    pub max_iterations: usize,
    /// Seed of the sampler, so results are reproducible.
    pub seed: u64,
}

impl Default for RansacParams {
    fn default() -> Self {
        Self {
            distance_threshold: 0.01,
            probability: 0.99,
            max_iterations: 1000,
            seed: 0,
        }
    }
}

/// The result of a plane fit.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneFit {
    /// The refined plane.
    pub plane: Plane,
    /// Indices of the points within `δ` of `plane`, ascending.
    pub inliers: Vec<usize>,
    /// Iterations run.
    pub iterations: usize,
}

impl PlaneFit {
    /// Indices of the points not in the consensus set, ascending.
    pub fn outliers(&self, n_points: usize) -> Vec<usize> {
        let mut out = Vec::with_capacity(n_points.saturating_sub(self.inliers.len()));
        let mut next = self.inliers.iter().peekable();
        for i in 0..n_points {
            if next.peek() == Some(&&i) {
                next.next();
            } else {
                out.push(i);
            }
        }
        out
    }
}

/// Eq. 4.2: iterations `k = log(1 − p) / log(1 − w^s)` for inlier ratio `w = 1 − ε`,
/// sample size `s`. Returns 0 when every point is an inlier and `usize::MAX` when none is.
pub fn adaptive_iterations(probability: f64, inlier_ratio: f64, sample_size: i32) -> usize {
    let w_s = inlier_ratio.clamp(0.0, 1.0).powi(sample_size);
    if w_s >= 1.0 {
        return 0;
    }
    if w_s <= 0.0 {
        return usize::MAX;
    }
    let k = (1.0 - probability).ln() / (1.0 - w_s).ln();
    if k.is_finite() {
        k.ceil().max(0.0) as usize
    } else {
        usize::MAX
    }
}

/// Fits a plane to `points` by RANSAC.
///
/// Errors: fewer than 3 points, non-finite points, invalid parameters, or no non-collinear
/// sample found (all points coincident or on one line).
pub fn ransac_plane(points: &[Point3<f64>], params: &RansacParams) -> Result<PlaneFit> {
    const STAGE: &str = "RANSAC plane";
    if !(params.distance_threshold.is_finite() && params.distance_threshold > 0.0) {
        return Err(PerceptionError::InvalidParameter {
            name: "distance_threshold",
            reason: "must be positive".into(),
        });
    }
    if !(params.probability > 0.0 && params.probability < 1.0) {
        return Err(PerceptionError::InvalidParameter {
            name: "probability",
            reason: "must be in (0, 1)".into(),
        });
    }
    if params.max_iterations == 0 {
        return Err(PerceptionError::InvalidParameter {
            name: "max_iterations",
            reason: "must be at least 1".into(),
        });
    }
    let n = points.len();
    if n < 3 {
        return Err(PerceptionError::TooFewPoints {
            stage: STAGE,
            got: n,
            need: 3,
        });
    }
    if points.iter().any(|p| !super::cloud::is_finite(p)) {
        return Err(PerceptionError::InvalidParameter {
            name: "points",
            reason: "contain non-finite coordinates".into(),
        });
    }
    let delta = params.distance_threshold;
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut best: Option<(Plane, usize)> = None;
    let mut needed = params.max_iterations;
    let mut iterations = 0;
    let mut draws = 0;
    // Degenerate draws (duplicates, collinear triples) do not count as iterations, but are
    // capped so an all-collinear input ends with an error instead of looping.
    let max_draws = params.max_iterations.saturating_mul(10).max(100);
    while iterations < needed.min(params.max_iterations) && draws < max_draws {
        draws += 1;
        let i = rng.random_range(0..n);
        let j = rng.random_range(0..n);
        let k = rng.random_range(0..n);
        if i == j || j == k || i == k {
            continue;
        }
        let Some(plane) = Plane::through(&points[i], &points[j], &points[k]) else {
            continue;
        };
        iterations += 1;
        let count = points
            .iter()
            .filter(|p| plane.signed_distance(p).abs() <= delta)
            .count();
        if best.is_none_or(|(_, c)| count > c) {
            best = Some((plane, count));
            needed = adaptive_iterations(params.probability, count as f64 / n as f64, 3);
        }
    }
    let Some((model, _)) = best else {
        return Err(PerceptionError::Degenerate(STAGE));
    };
    let consensus: Vec<Point3<f64>> = points
        .iter()
        .filter(|p| model.signed_distance(p).abs() <= delta)
        .copied()
        .collect();
    let plane = Plane::fit_least_squares(&consensus).unwrap_or(model);
    let inliers: Vec<usize> = (0..n)
        .filter(|&i| plane.signed_distance(&points[i]).abs() <= delta)
        .collect();
    Ok(PlaneFit {
        plane,
        inliers,
        iterations,
    })
}

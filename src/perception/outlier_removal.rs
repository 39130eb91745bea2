//! Statistical outlier removal (thesis 4.2.1, Rusu; PCL's StatisticalOutlierRemoval).
//!
//! For every point `p_i` the mean distance `d̄_i` to its `k` nearest neighbours is computed;
//! with `μ = (1/n) Σ d̄_i` and `σ² = 1/(n−1) Σ (d̄_i − μ)²`, points with `d̄_i > T = μ + α·σ`
//! are trimmed. Sparse flying pixels and isolated returns have large `d̄_i` and go.
//! The neighbours are exact: from a voxel grid ([`KnnGrid`]) when the points are dense
//! enough for one, from the k-d tree otherwise.

use nalgebra::Point3;

use super::error::{PerceptionError, Result};
use super::kdtree::PointTree;
use super::knn_grid::KnnGrid;
use super::organized_knn::mean_knn_distances;
use super::organized_roi::OrganizedRoi;

/// Parameters of the filter. The thesis uses `k = 50`, `α = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutlierRemovalParams {
    /// Neighbours per point (`k`). Clamped to `n − 1` for smaller sets.
    pub k: usize,
    /// Standard deviation multiplier (`α`).
    pub alpha: f64,
}

impl Default for OutlierRemovalParams {
    fn default() -> Self {
        Self { k: 50, alpha: 1.0 }
    }
}

/// Returns the points that pass the filter, in their input order.
///
/// Errors: fewer than 2 points, a non-finite point, `k == 0` or a non-finite `α`.
pub fn remove_statistical_outliers(
    points: &[Point3<f64>],
    params: &OutlierRemovalParams,
) -> Result<Vec<Point3<f64>>> {
    let keep = statistical_inlier_mask(points, params)?;
    Ok(points
        .iter()
        .zip(&keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect())
}

/// [`remove_statistical_outliers`] of an organized ROI's points, with the same result, found
/// from image neighbourhoods ([`mean_knn_distances`]): several times faster on camera frames.
pub fn remove_statistical_outliers_organized(
    roi: &OrganizedRoi,
    params: &OutlierRemovalParams,
) -> Result<Vec<Point3<f64>>> {
    check(roi.points(), params)?;
    let k = params.k.min(roi.len() - 1);
    let mean_dist = mean_knn_distances(roi, k, STAGE)?;
    let keep = threshold(&mean_dist, params.alpha);
    Ok(roi
        .points()
        .iter()
        .zip(&keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect())
}

const STAGE: &str = "statistical outlier removal";

fn check(points: &[Point3<f64>], params: &OutlierRemovalParams) -> Result<()> {
    if params.k == 0 {
        return Err(PerceptionError::InvalidParameter {
            name: "k",
            reason: "must be at least 1".into(),
        });
    }
    if !params.alpha.is_finite() {
        return Err(PerceptionError::InvalidParameter {
            name: "alpha",
            reason: "must be finite".into(),
        });
    }
    if points.len() < 2 {
        return Err(PerceptionError::TooFewPoints {
            stage: STAGE,
            got: points.len(),
            need: 2,
        });
    }
    if points.iter().any(|p| !super::cloud::is_finite(p)) {
        return Err(PerceptionError::InvalidParameter {
            name: "points",
            reason: "contain non-finite coordinates (extract the ROI first)".into(),
        });
    }
    Ok(())
}

/// `mask[i]` is true when point `i` passes the filter.
pub fn statistical_inlier_mask(
    points: &[Point3<f64>],
    params: &OutlierRemovalParams,
) -> Result<Vec<bool>> {
    check(points, params)?;
    let n = points.len();
    let k = params.k.min(n - 1);
    let mean_dist: Vec<f64> = match KnnGrid::for_knn(points, k, STAGE)? {
        Some(grid) => {
            let mut scratch = Vec::new();
            points
                .iter()
                .enumerate()
                .map(|(i, p)| grid.mean_knn_distance(p, i, k, &mut scratch))
                .collect()
        }
        None => {
            let tree = PointTree::new(points, STAGE)?;
            points
                .iter()
                .enumerate()
                .map(|(i, p)| tree.mean_knn_distance(p, i, k))
                .collect()
        }
    };
    Ok(threshold(&mean_dist, params.alpha))
}

/// Keeps `d̄_i ≤ μ + α·σ` (at least two distances).
fn threshold(mean_dist: &[f64], alpha: f64) -> Vec<bool> {
    let n = mean_dist.len();
    let mu = mean_dist.iter().sum::<f64>() / n as f64;
    let var = mean_dist.iter().map(|d| (d - mu) * (d - mu)).sum::<f64>() / (n - 1) as f64;
    let threshold = mu + alpha * var.sqrt();
    mean_dist.iter().map(|d| *d <= threshold).collect()
}

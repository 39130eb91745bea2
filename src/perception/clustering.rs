//! Euclidean cluster extraction (Rusu; PCL's EuclideanClusterExtraction): two points belong
//! to the same cluster when a chain of points links them with every step shorter than
//! `tolerance`. Flood fill over fixed-radius k-d tree neighbourhoods.

use nalgebra::Point3;

use super::error::{PerceptionError, Result};
use super::kdtree::PointTree;

/// Clustering parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClusterParams {
    /// Largest step between neighbouring points of one cluster (metres).
    pub tolerance: f64,
    /// Clusters with fewer points are dropped.
    pub min_size: usize,
    /// Clusters with more points are dropped.
    pub max_size: usize,
}

impl Default for ClusterParams {
    fn default() -> Self {
        Self {
            tolerance: 0.02,
            min_size: 1,
            max_size: usize::MAX,
        }
    }
}

/// The clusters of `points` as lists of indices (each ascending), largest cluster first;
/// ties keep the order of their smallest index.
///
/// Errors: no points, a non-finite point or a non-positive tolerance.
pub fn euclidean_clusters(
    points: &[Point3<f64>],
    params: &ClusterParams,
) -> Result<Vec<Vec<usize>>> {
    const STAGE: &str = "Euclidean clustering";
    if !(params.tolerance.is_finite() && params.tolerance > 0.0) {
        return Err(PerceptionError::InvalidParameter {
            name: "tolerance",
            reason: "must be positive".into(),
        });
    }
    if points.iter().any(|p| !super::cloud::is_finite(p)) {
        return Err(PerceptionError::InvalidParameter {
            name: "points",
            reason: "contain non-finite coordinates".into(),
        });
    }
    let tree = PointTree::new(points, STAGE)?;
    let mut visited = vec![false; points.len()];
    let mut clusters = Vec::new();
    let mut frontier = Vec::new();
    for seed in 0..points.len() {
        if visited[seed] {
            continue;
        }
        visited[seed] = true;
        let mut cluster = vec![seed];
        frontier.clear();
        frontier.push(seed);
        while let Some(i) = frontier.pop() {
            tree.for_each_within(&points[i], params.tolerance, |j| {
                if !visited[j] {
                    visited[j] = true;
                    cluster.push(j);
                    frontier.push(j);
                }
            });
        }
        if cluster.len() >= params.min_size && cluster.len() <= params.max_size {
            cluster.sort_unstable();
            clusters.push(cluster);
        }
    }
    clusters.sort_by(|a, b| b.len().cmp(&a.len()).then(a[0].cmp(&b[0])));
    Ok(clusters)
}

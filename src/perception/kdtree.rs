//! A k-d tree over a point set (the `kiddo` crate), built once per region and queried for
//! k nearest neighbours and fixed-radius neighbourhoods.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::Point3;

use super::error::{PerceptionError, Result};

/// A k-d tree whose items are indices into the slice it was built from.
pub struct PointTree {
    tree: ImmutableKdTree<f64, 3>,
    len: usize,
}

impl PointTree {
    /// Builds the tree. The points must be finite.
    pub fn new(points: &[Point3<f64>], stage: &'static str) -> Result<Self> {
        if points.is_empty() {
            return Err(PerceptionError::TooFewPoints {
                stage,
                got: 0,
                need: 1,
            });
        }
        if points.len() > u32::MAX as usize {
            return Err(PerceptionError::InvalidParameter {
                name: "points",
                reason: "more than u32::MAX points".into(),
            });
        }
        let coords: Vec<[f64; 3]> = points.iter().map(|p| [p.x, p.y, p.z]).collect();
        let tree = ImmutableKdTree::new_from_slice(&coords).map_err(|e| {
            PerceptionError::InvalidParameter {
                name: "points",
                reason: format!("k-d tree construction failed: {e:?}"),
            }
        })?;
        Ok(Self {
            tree,
            len: points.len(),
        })
    }

    /// Number of points in the tree.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the tree is empty (never, by construction).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Mean Euclidean distance from `query` to its `k` nearest neighbours other than the
    /// point with index `self_index` (the query point itself).
    pub fn mean_knn_distance(&self, query: &Point3<f64>, self_index: usize, k: usize) -> f64 {
        let Some(n) = NonZero::new(k + 1) else {
            return 0.0;
        };
        let found = self
            .tree
            .query(&[query.x, query.y, query.z])
            .nearest_n::<SquaredEuclidean<f64>>(n)
            .unsorted()
            .execute();
        let mut sum = 0.0;
        let mut count = 0usize;
        let mut skipped_self = false;
        for r in &found {
            if !skipped_self && r.item as usize == self_index {
                skipped_self = true;
                continue;
            }
            if count < k {
                sum += r.distance.sqrt();
                count += 1;
            }
        }
        if count == 0 {
            0.0
        } else {
            sum / count as f64
        }
    }

    /// Distance from `query` to its `n`-th nearest point (the query itself counts if stored).
    pub fn kth_distance(&self, query: &Point3<f64>, n: usize) -> f64 {
        let Some(n) = NonZero::new(n.min(self.len)) else {
            return 0.0;
        };
        self.tree
            .query(&[query.x, query.y, query.z])
            .nearest_n::<SquaredEuclidean<f64>>(n)
            .execute()
            .last()
            .map(|r| r.distance.sqrt())
            .unwrap_or(0.0)
    }

    /// Calls `visit(index)` for every point within `radius` of `query` (inclusive).
    pub fn for_each_within(&self, query: &Point3<f64>, radius: f64, mut visit: impl FnMut(usize)) {
        self.tree
            .query(&[query.x, query.y, query.z])
            .within::<SquaredEuclidean<f64>>(radius * radius)
            .unsorted()
            .visit(|r| visit(r.item as usize));
    }
}

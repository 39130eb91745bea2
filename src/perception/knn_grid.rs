//! Exact k-nearest-neighbour mean distances on a uniform voxel grid, for the statistical
//! outlier filter. Points are bucketed by a counting sort into cubes of side `c`; a query scans
//! the cubes within Chebyshev ring `R` of its own cube, and every point closer than `R·c` is
//! then among the candidates, so once the k-th smallest candidate distance is `≤ R·c` the
//! answer is exact; otherwise the ring grows. `c` is set to the 90th percentile of the k-th
//! neighbour distance of a few sample points (found with the k-d tree), so most queries finish
//! at `R = 1` after a few hundred distance evaluations and one selection. On the benchmark's door
//! ROI this takes a third to a half of the time of the k-d tree's k-nearest query.

use nalgebra::{Point3, Vector3};

use super::error::Result;
use super::kdtree::PointTree;

/// A grid over a point set.
pub struct KnnGrid {
    cell: f64,
    min: Vector3<f64>,
    dims: [usize; 3],
    /// `cell_start[c]..cell_start[c + 1]` indexes `sorted` for cell `c`.
    cell_start: Vec<u32>,
    /// Points ordered by cell, with their input index.
    sorted: Vec<(Point3<f64>, u32)>,
}

/// Queries start by scanning this many rings of cells of side `d_k / START_RING`. Tried:
/// 2 (a `2.5·d_k` cube of smaller cells instead of a `3·d_k` one) was no faster.
const START_RING: usize = 1;

/// Most cells a grid may have before the caller should use the k-d tree instead.
const MAX_CELLS: usize = 1 << 22;

impl KnnGrid {
    /// Builds a grid sized for `k`-neighbour queries, or `None` when the points are too spread
    /// (or too few) for a dense grid to pay off. Points must be finite; `k ≥ 1`.
    pub fn for_knn(points: &[Point3<f64>], k: usize, stage: &'static str) -> Result<Option<Self>> {
        let n = points.len();
        if n < 4 * k.max(1) {
            return Ok(None);
        }
        // Cell side: the 90th percentile of the k-th neighbour distance over up to 33 evenly
        // spaced samples, so that most queries are answered by the first ring.
        let tree = PointTree::new(points, stage)?;
        let step = (n / 33).max(1);
        let mut kth: Vec<f64> = (0..n)
            .step_by(step)
            .map(|i| tree.kth_distance(&points[i], k + 1))
            .filter(|d| *d > 0.0)
            .collect();
        if kth.is_empty() {
            return Ok(None);
        }
        let mid = (kth.len() * 9 / 10).min(kth.len() - 1);
        let (_, cell, _) = kth.select_nth_unstable_by(mid, f64::total_cmp);
        let cell = *cell / START_RING as f64;
        let mut min = points[0].coords;
        let mut max = points[0].coords;
        for p in points {
            min = min.inf(&p.coords);
            max = max.sup(&p.coords);
        }
        let extent = (max - min) / cell;
        let dims = [
            extent.x.floor() as usize + 1,
            extent.y.floor() as usize + 1,
            extent.z.floor() as usize + 1,
        ];
        let cells = dims[0]
            .checked_mul(dims[1])
            .and_then(|c| c.checked_mul(dims[2]));
        match cells {
            Some(c) if c <= MAX_CELLS && c <= 64 * n => {}
            _ => return Ok(None),
        }
        let ncells = dims[0] * dims[1] * dims[2];
        let mut grid = Self {
            cell,
            min,
            dims,
            cell_start: vec![0; ncells + 1],
            sorted: Vec::with_capacity(n),
        };
        let keys: Vec<usize> = points
            .iter()
            .map(|p| grid.key(&grid.coords_of(p)))
            .collect();
        for &key in &keys {
            grid.cell_start[key + 1] += 1;
        }
        for c in 0..ncells {
            grid.cell_start[c + 1] += grid.cell_start[c];
        }
        let mut fill = grid.cell_start.clone();
        grid.sorted.resize(n, (Point3::origin(), 0));
        for (i, &key) in keys.iter().enumerate() {
            grid.sorted[fill[key] as usize] = (points[i], i as u32);
            fill[key] += 1;
        }
        Ok(Some(grid))
    }

    fn coords_of(&self, p: &Point3<f64>) -> [usize; 3] {
        let c = (p.coords - self.min) / self.cell;
        [
            (c.x.max(0.0) as usize).min(self.dims[0] - 1),
            (c.y.max(0.0) as usize).min(self.dims[1] - 1),
            (c.z.max(0.0) as usize).min(self.dims[2] - 1),
        ]
    }

    fn key(&self, c: &[usize; 3]) -> usize {
        c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2])
    }

    /// Mean distance from `query` (input index `self_index`) to its `k` nearest other points,
    /// exact. `scratch` is reused between calls to avoid allocation.
    pub fn mean_knn_distance(
        &self,
        query: &Point3<f64>,
        self_index: usize,
        k: usize,
        scratch: &mut Vec<f64>,
    ) -> f64 {
        let c = self.coords_of(query);
        let max_ring = self.dims.iter().copied().max().unwrap_or(1);
        let mut ring = START_RING.min(max_ring);
        loop {
            scratch.clear();
            let lo = |a: usize| c[a].saturating_sub(ring);
            let hi = |a: usize| (c[a] + ring).min(self.dims[a] - 1);
            for z in lo(2)..=hi(2) {
                for y in lo(1)..=hi(1) {
                    let row = self.key(&[0, y, z]);
                    let start = self.cell_start[row + lo(0)] as usize;
                    let end = self.cell_start[row + hi(0) + 1] as usize;
                    for (p, i) in &self.sorted[start..end] {
                        if *i as usize != self_index {
                            scratch.push((p - query).norm_squared());
                        }
                    }
                }
            }
            let covered = self.cell * ring as f64;
            if scratch.len() >= k {
                let (smaller, kth, _) = scratch.select_nth_unstable_by(k - 1, f64::total_cmp);
                let kth = *kth;
                if kth <= covered * covered || ring >= max_ring {
                    let sum: f64 = smaller.iter().map(|d| d.sqrt()).sum::<f64>() + kth.sqrt();
                    return sum / k as f64;
                }
            } else if ring >= max_ring {
                // Fewer than k other points in the whole set.
                let n = scratch.len().max(1);
                return scratch.iter().map(|d| d.sqrt()).sum::<f64>() / n as f64;
            }
            ring += 1;
        }
    }
}

//! Voxel-grid downsampling (thesis 4.2.1, PCL's VoxelGrid): space is cut into cubes of side
//! `leaf`, and the points in each occupied voxel `A` are replaced by their centroid
//! `(x̄, ȳ, z̄) = (1/s) Σ_{(x,y,z) ∈ A} (x, y, z)`. The centroid, rather than the voxel
//! centre, keeps the underlying surface where it is.

use nalgebra::{Point3, Vector3};

use super::cloud::is_finite;
use super::error::{PerceptionError, Result};

/// Downsamples `points` to one centroid per occupied voxel of side `leaf` (metres). The output
/// is ordered by voxel (x fastest), so it is deterministic.
///
/// Errors: no points, a non-finite point, a non-positive `leaf`, or a grid too fine for the
/// extent (more than 2⁶³ voxels).
pub fn voxel_downsample(points: &[Point3<f64>], leaf: f64) -> Result<Vec<Point3<f64>>> {
    const STAGE: &str = "voxel grid";
    if !(leaf.is_finite() && leaf > 0.0) {
        return Err(PerceptionError::InvalidParameter {
            name: "leaf",
            reason: format!("must be positive and finite, got {leaf}"),
        });
    }
    if points.is_empty() {
        return Err(PerceptionError::TooFewPoints {
            stage: STAGE,
            got: 0,
            need: 1,
        });
    }
    if points.iter().any(|p| !is_finite(p)) {
        return Err(PerceptionError::InvalidParameter {
            name: "points",
            reason: "contain non-finite coordinates".into(),
        });
    }
    let mut min = points[0].coords;
    let mut max = points[0].coords;
    for p in points {
        min = min.inf(&p.coords);
        max = max.sup(&p.coords);
    }
    let cells = (max - min).map(|e| (e / leaf).floor() + 1.0);
    if cells.x * cells.y * cells.z > 9.2e18 {
        return Err(PerceptionError::InvalidParameter {
            name: "leaf",
            reason: format!(
                "{leaf} m is too small for a cloud spanning {:?} m",
                max - min
            ),
        });
    }
    let (nx, ny) = (cells.x as u64, cells.y as u64);
    let mut keyed: Vec<(u64, u32)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let c = (p.coords - min).map(|e| (e / leaf).floor());
            let key = c.x as u64 + nx * (c.y as u64 + ny * c.z as u64);
            (key, i as u32)
        })
        .collect();
    keyed.sort_unstable();
    let mut out = Vec::new();
    let mut start = 0;
    while start < keyed.len() {
        let key = keyed[start].0;
        let mut sum = Vector3::zeros();
        let mut end = start;
        while end < keyed.len() && keyed[end].0 == key {
            sum += points[keyed[end].1 as usize].coords;
            end += 1;
        }
        out.push(Point3::from(sum / (end - start) as f64));
        start = end;
    }
    Ok(out)
}

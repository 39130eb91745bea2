//! Exact k-nearest-neighbour mean distances on an organized ROI, from image neighbourhoods.
//!
//! A camera's points lie on the rays of their pixels, so the points of the pixel columns right
//! of column `c` lie beyond a plane through the optical centre that the points of columns `≤ c`
//! stay in front of (likewise for rows). A point's `k` nearest neighbours are first sought in
//! the `(2r+1)²` window of grid cells around it; every point outside the window lies beyond one
//! of the window's four side planes, so is at least as far as the nearest of those planes. When
//! the `k`-th candidate distance is within that bound, the window's answer is exact. Otherwise
//! the window grows, and the few points it never settles (flying pixels, isolated returns) are
//! answered by a k-d tree over the whole ROI.
//!
//! The side planes are measured, not assumed: the ratios `x/z` of each column's points (and
//! `y/z` of each row's) must be separated from the next column's; where they are not (a cloud
//! that is not a pinhole image, points behind the camera) the bound is zero there and the
//! k-d tree answers. So the result equals a brute-force search for any input.

use super::error::Result;
use super::kdtree::PointTree;
use super::organized_roi::{OrganizedRoi, MISSING};

/// Squared distances at or above this come from a grid cell without a point.
const MISSING_SQUARED: f64 = MISSING * 1e-10;

/// How points beyond one grid line can be bounded away.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Separator {
    /// No point lies beyond the line.
    Nothing,
    /// The plane `a = m·z` (`a` is `x` for columns, `y` for rows); `s = 1 / √(1 + m²)` turns
    /// `|a − m·z|` into the distance from it.
    Plane { m: f64, s: f64 },
    /// The points on both sides are not separated by any plane of this family.
    Unknown,
}

/// Planes through the optical centre between neighbouring grid columns (`u = x/z`) and rows
/// (`v = y/z`). `between[c]` separates lines `0..=c` from `c+1..`: points on the near side
/// have ratio `< m`, points beyond `> m`.
struct Separators {
    between: Vec<Separator>,
}

impl Separators {
    /// `ratio(i)` and `line(i)` for every finite point `i`; `lines` lines in all.
    fn measure(
        lines: usize,
        n: usize,
        ratio: impl Fn(usize) -> Option<f64>,
        line: impl Fn(usize) -> usize,
    ) -> Self {
        let mut lo = vec![f64::INFINITY; lines];
        let mut hi = vec![f64::NEG_INFINITY; lines];
        let mut valid = true;
        for i in 0..n {
            match ratio(i) {
                Some(r) => {
                    let l = line(i);
                    lo[l] = lo[l].min(r);
                    hi[l] = hi[l].max(r);
                }
                None => valid = false,
            }
        }
        if !valid {
            return Self {
                between: vec![Separator::Unknown; lines.saturating_sub(1)],
            };
        }
        // suffix_lo[c] = min of lo over lines c.., prefix max of hi built on the way.
        let mut suffix_lo = lo.clone();
        for c in (0..lines.saturating_sub(1)).rev() {
            suffix_lo[c] = suffix_lo[c].min(suffix_lo[c + 1]);
        }
        let mut prefix_hi = f64::NEG_INFINITY;
        let between = (0..lines.saturating_sub(1))
            .map(|c| {
                prefix_hi = prefix_hi.max(hi[c]);
                let beyond = suffix_lo[c + 1];
                if prefix_hi == f64::NEG_INFINITY || beyond == f64::INFINITY {
                    Separator::Nothing
                } else if prefix_hi < beyond {
                    let m = 0.5 * (prefix_hi + beyond);
                    Separator::Plane {
                        m,
                        s: 1.0 / (1.0 + m * m).sqrt(),
                    }
                } else {
                    Separator::Unknown
                }
            })
            .collect();
        Self { between }
    }

    /// Lower bound on the distance from a point with coordinates `(a, z)` (`a` the column's
    /// or row's coordinate: `x` or `y`) on line `l` to any point on lines `> b` (`beyond =
    /// true`, `l ≤ b`) or `≤ b` (`beyond = false`, `l > b`).
    #[inline]
    fn bound(&self, b: usize, a: f64, z: f64, beyond: bool) -> f64 {
        match self.between[b] {
            Separator::Nothing => f64::INFINITY,
            Separator::Plane { m, s } => {
                let d = if beyond { m * z - a } else { a - m * z } * s;
                d.max(0.0)
            }
            Separator::Unknown => 0.0,
        }
    }
}

/// How [`mean_knn_distances`] found its answers.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KnnSearchStats {
    /// Points settled by an image window.
    pub by_window: usize,
    /// Points the k-d tree answered (flying pixels, isolated returns, non-camera grids).
    pub by_tree: usize,
    /// Window radii tried, summed over points (a point settled at its first try adds 1).
    pub windows_tried: usize,
}

/// `out[i]` is the mean distance from point `i` of the ROI to its `k` nearest other points
/// (`k` is clamped to `n − 1`), exactly as a brute-force search gives it.
pub fn mean_knn_distances(roi: &OrganizedRoi, k: usize, stage: &'static str) -> Result<Vec<f64>> {
    mean_knn_distances_with_stats(roi, k, stage).map(|(d, _)| d)
}

/// [`mean_knn_distances`], with how the answers were found.
pub fn mean_knn_distances_with_stats(
    roi: &OrganizedRoi,
    k: usize,
    stage: &'static str,
) -> Result<(Vec<f64>, KnnSearchStats)> {
    let points = roi.points();
    let n = points.len();
    let k = k.min(n.saturating_sub(1));
    let mut stats = KnnSearchStats::default();
    if k == 0 {
        return Ok((vec![0.0; n], stats));
    }
    let (cols, rows) = roi.grid_size();
    let ratio = |i: usize, a: f64| {
        let z = points[i].z;
        (z > 0.0).then(|| a / z)
    };
    let col_seps = Separators::measure(cols, n, |i| ratio(i, points[i].x), |i| roi.cell_of(i).0);
    let row_seps = Separators::measure(rows, n, |i| ratio(i, points[i].y), |i| roi.cell_of(i).1);
    let (xs, ys, zs) = roi.grid();
    // Radii from the smallest window holding k others to three times it; a point starts at
    // the radius its predecessor (its image neighbour) settled at, and after a run of first-try
    // settlements tries one smaller, so the search follows the noise and the edges.
    let r_min = (1..).find(|r| (2 * r + 1) * (2 * r + 1) > k).unwrap_or(1);
    let r_max = 3 * r_min;
    let mut start = r_min;
    let mut streak = 0;
    let mut squared: Vec<u64> = Vec::with_capacity((2 * r_max + 1) * (2 * r_max + 1));
    let mut out = vec![f64::NAN; n];
    let mut unsettled = Vec::new();
    for (i, p) in points.iter().enumerate() {
        let (c, r) = roi.cell_of(i);
        let mut settled = None;
        for radius in start..=r_max {
            stats.windows_tried += 1;
            let (c0, c1) = (c.saturating_sub(radius), (c + radius).min(cols - 1));
            let (r0, r1) = (r.saturating_sub(radius), (r + radius).min(rows - 1));
            let whole_grid = c0 == 0 && r0 == 0 && c1 + 1 == cols && r1 + 1 == rows;
            let mut bound = f64::INFINITY;
            if c1 + 1 < cols {
                bound = bound.min(col_seps.bound(c1, p.x, p.z, true));
            }
            if c0 > 0 {
                bound = bound.min(col_seps.bound(c0 - 1, p.x, p.z, false));
            }
            if r1 + 1 < rows {
                bound = bound.min(row_seps.bound(r1, p.y, p.z, true));
            }
            if r0 > 0 {
                bound = bound.min(row_seps.bound(r0 - 1, p.y, p.z, false));
            }
            squared.clear();
            for row in r0..=r1 {
                let span = row * cols + c0..=row * cols + c1;
                let (x, y, z) = (&xs[span.clone()], &ys[span.clone()], &zs[span]);
                squared.extend(x.iter().zip(y).zip(z).map(|((x, y), z)| {
                    let (dx, dy, dz) = (x - p.x, y - p.y, z - p.z);
                    (dx * dx + dy * dy + dz * dz).to_bits()
                }));
            }
            if squared.len() > k {
                // Non-negative floats order as their bits; index k is the (k+1)-th smallest,
                // the point itself (distance 0) included.
                let (nearest, kth, _) = squared.select_nth_unstable(k);
                let kth_squared = f64::from_bits(*kth);
                if kth_squared < MISSING_SQUARED && kth_squared <= bound * bound {
                    let sum: f64 = nearest
                        .iter()
                        .map(|d| f64::from_bits(*d).sqrt())
                        .sum::<f64>()
                        + kth_squared.sqrt();
                    out[i] = sum / k as f64;
                    settled = Some(radius);
                    break;
                }
            }
            if whole_grid {
                break;
            }
        }
        match settled {
            Some(radius) => {
                stats.by_window += 1;
                if radius == start {
                    streak += 1;
                    if streak >= 8 && start > r_min {
                        start -= 1;
                        streak = 0;
                    }
                } else {
                    start = radius;
                    streak = 0;
                }
            }
            None => unsettled.push(i),
        }
    }
    stats.by_tree = unsettled.len();
    if !unsettled.is_empty() {
        let tree = PointTree::new(points, stage)?;
        for i in unsettled {
            out[i] = tree.mean_knn_distance(&points[i], i, k);
        }
    }
    Ok((out, stats))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::cloud::OrganizedCloud;
    use crate::perception::roi::PixelBox;
    use crate::perception::synthetic::{
        door_scene, level_camera_pose, render, DoorSpec, HandleSpec, PinholeCamera, SensorNoise,
    };
    use nalgebra::{Isometry3, Point3, Vector3};

    fn brute_force(points: &[Point3<f64>], k: usize) -> Vec<f64> {
        let k = k.min(points.len() - 1);
        points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut d: Vec<f64> = points
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(_, q)| (q - p).norm())
                    .collect();
                d.sort_by(f64::total_cmp);
                d[..k].iter().sum::<f64>() / k as f64
            })
            .collect()
    }

    fn assert_close(a: &[f64], b: &[f64]) {
        assert_eq!(a.len(), b.len());
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= 1e-12 * y.max(1.0),
                "point {i}: {x} against {y}"
            );
        }
    }

    fn frame(noise: SensorNoise) -> (OrganizedCloud, PixelBox) {
        let camera = PinholeCamera {
            width: 96,
            height: 72,
            fx: 80.0,
            fy: 80.0,
            cx: 47.5,
            cy: 35.5,
        };
        let scene = door_scene(&[DoorSpec {
            center: Point3::new(0.05, 0.0, 1.4),
            yaw: 20f64.to_radians(),
            size: Vector3::new(0.9, 2.0, 0.04),
            handles: vec![HandleSpec::bar((0.3, 0.0), true)],
        }]);
        let frame = render(&camera, &scene.boxes, &noise, level_camera_pose(1.0));
        let bbox = PixelBox {
            x_min: 10,
            y_min: 5,
            x_max: 80,
            y_max: 66,
        };
        (frame.cloud, bbox)
    }

    #[test]
    fn equals_brute_force_on_a_noisy_frame_with_flying_pixels() {
        let noise = SensorNoise {
            outlier_fraction: 0.03,
            missing_fraction: 0.05,
            ..SensorNoise::default()
        };
        let (cloud, bbox) = frame(noise);
        for stride in [1, 2] {
            let roi = OrganizedRoi::extract(&cloud, &bbox, stride).unwrap();
            for k in [1, 8, 50] {
                let fast = mean_knn_distances(&roi, k, "test").unwrap();
                assert_close(&fast, &brute_force(roi.points(), k));
            }
        }
    }

    #[test]
    fn equals_brute_force_when_the_grid_is_not_a_camera_image() {
        // Rows of random points: no column planes separate them, so the k-d tree answers.
        let (w, h) = (20, 15);
        let points: Vec<Point3<f64>> = (0..w * h)
            .map(|i| {
                let t = i as f64 * 0.618_033_988_7;
                Point3::new((t * 7.3).sin(), (t * 3.1).cos(), 1.0 + (t * 1.7).fract())
            })
            .collect();
        let cloud =
            OrganizedCloud::from_points(w, h, &points, None, Isometry3::identity()).unwrap();
        let bbox = PixelBox {
            x_min: 0,
            y_min: 0,
            x_max: w as i64 - 1,
            y_max: h as i64 - 1,
        };
        let roi = OrganizedRoi::extract(&cloud, &bbox, 1).unwrap();
        let fast = mean_knn_distances(&roi, 10, "test").unwrap();
        assert_close(&fast, &brute_force(roi.points(), 10));
    }

    #[test]
    fn tiny_sets_clamp_k() {
        let points = [Point3::new(0.0, 0.0, 1.0), Point3::new(0.125, 0.0, 1.0)];
        let cloud =
            OrganizedCloud::from_points(2, 1, &points, None, Isometry3::identity()).unwrap();
        let bbox = PixelBox {
            x_min: 0,
            y_min: 0,
            x_max: 1,
            y_max: 0,
        };
        let roi = OrganizedRoi::extract(&cloud, &bbox, 1).unwrap();
        let d = mean_knn_distances(&roi, 50, "test").unwrap();
        assert_close(&d, &[0.125, 0.125]);
    }
}

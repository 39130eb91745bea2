//! A plane in Hessian normal form, `n·p + d = 0` with `|n| = 1`, and its least-squares fit.

use nalgebra::{Matrix3, Point3, Unit, Vector3};

use super::error::{PerceptionError, Result};

/// A plane `n·p + d = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// Unit normal `n = (a, b, c)`.
    pub normal: Unit<Vector3<f64>>,
    /// Offset `d`.
    pub d: f64,
}

impl Plane {
    /// The plane through three points, `n = (b − a) × (c − a) / |…|`, or `None` when they are
    /// (nearly) collinear: `|(b − a) × (c − a)| ≤ 1e−9 · |b − a| · |c − a|`.
    pub fn through(a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> Option<Self> {
        let u = b - a;
        let v = c - a;
        let cross = u.cross(&v);
        let norm = cross.norm();
        let spans_plane = norm > 1e-9 * u.norm() * v.norm(); // false for NaN
        if !spans_plane || norm == 0.0 {
            return None;
        }
        let normal = Unit::new_unchecked(cross / norm);
        Some(Self {
            normal,
            d: -normal.dot(&a.coords),
        })
    }

    /// Signed distance `n·p + d`.
    #[inline]
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        self.normal.dot(&p.coords) + self.d
    }

    /// The same plane with the opposite normal.
    pub fn flipped(&self) -> Self {
        Self {
            normal: -self.normal,
            d: -self.d,
        }
    }

    /// Least-squares plane through `points`: it passes through the centroid `c` and its normal
    /// is the eigenvector of the scatter matrix `Σ (p − c)(p − c)ᵀ` with the smallest
    /// eigenvalue (the direction of least spread), minimising `Σ (n·p + d)²`.
    ///
    /// Errors: fewer than 3 points, or points spread along fewer than two directions
    /// (second-smallest eigenvalue ≤ 1e−12 of the largest).
    pub fn fit_least_squares(points: &[Point3<f64>]) -> Result<Self> {
        let Some(first) = points.first() else {
            return Err(PerceptionError::TooFewPoints {
                stage: LEAST_SQUARES,
                got: 0,
                need: 3,
            });
        };
        let mut sums = ScatterSums::around(*first);
        for p in points {
            sums.add(p);
        }
        sums.fit()
    }
}

const LEAST_SQUARES: &str = "least-squares plane fit";

/// Running sums for [`Plane::fit_least_squares`] over points streamed one at a time (pixels of
/// a frame), taken relative to a point near them so that millions of points at metres from the
/// origin keep the scatter's precision.
#[derive(Debug, Clone)]
pub struct ScatterSums {
    origin: Vector3<f64>,
    count: usize,
    sum: Vector3<f64>,
    sum_outer: Matrix3<f64>,
}

impl ScatterSums {
    /// Empty sums; `origin` is any point near the data (a centroid, the first point).
    pub fn around(origin: Point3<f64>) -> Self {
        Self {
            origin: origin.coords,
            count: 0,
            sum: Vector3::zeros(),
            sum_outer: Matrix3::zeros(),
        }
    }

    /// Adds one point.
    #[inline]
    pub fn add(&mut self, p: &Point3<f64>) {
        let q = p.coords - self.origin;
        self.count += 1;
        self.sum += q;
        self.sum_outer += q * q.transpose();
    }

    /// Number of points added.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The centroid of the points added (`None` when empty).
    pub fn centroid(&self) -> Option<Point3<f64>> {
        (self.count > 0).then(|| Point3::from(self.origin + self.sum / self.count as f64))
    }

    /// The least-squares plane of the points added (see [`Plane::fit_least_squares`]).
    pub fn fit(&self) -> Result<Plane> {
        if self.count < 3 {
            return Err(PerceptionError::TooFewPoints {
                stage: LEAST_SQUARES,
                got: self.count,
                need: 3,
            });
        }
        let n = self.count as f64;
        let mean = self.sum / n;
        let scatter = self.sum_outer - mean * mean.transpose() * n;
        let c = self.origin + mean;
        let eig = scatter.symmetric_eigen();
        let mut order = [0usize, 1, 2];
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let (smallest, middle, largest) = (
            order[0],
            eig.eigenvalues[order[1]],
            eig.eigenvalues[order[2]],
        );
        let spread = largest.is_finite() && largest > 0.0 && middle > 1e-12 * largest;
        if !spread {
            return Err(PerceptionError::Degenerate(LEAST_SQUARES));
        }
        let normal = Unit::new_normalize(eig.eigenvectors.column(smallest).into_owned());
        Ok(Plane {
            normal,
            d: -normal.dot(&c),
        })
    }
}

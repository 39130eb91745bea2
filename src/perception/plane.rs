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
        const STAGE: &str = "least-squares plane fit";
        if points.len() < 3 {
            return Err(PerceptionError::TooFewPoints {
                stage: STAGE,
                got: points.len(),
                need: 3,
            });
        }
        let n = points.len() as f64;
        let c = points
            .iter()
            .fold(Vector3::zeros(), |acc, p| acc + p.coords)
            / n;
        let mut scatter = Matrix3::zeros();
        for p in points {
            let q = p.coords - c;
            scatter += q * q.transpose();
        }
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
            return Err(PerceptionError::Degenerate(STAGE));
        }
        let normal = Unit::new_normalize(eig.eigenvectors.column(smallest).into_owned());
        Ok(Self {
            normal,
            d: -normal.dot(&c),
        })
    }
}

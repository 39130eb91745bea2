//! Oriented planes `{x : n·x = d}` (door panels, walls, table tops).

use nalgebra::{Isometry3, Point3, Unit, Vector3};

use super::{pose::unit_direction, GeometryError};

/// The plane `n · x = d` with unit normal `n`; the positive side is where `n · x > d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    pub normal: Unit<Vector3<f64>>,
    pub offset: f64,
}

impl Plane {
    /// The plane through `point` with normal direction `normal` (need not be unit length).
    pub fn from_point_normal(
        point: Point3<f64>,
        normal: Vector3<f64>,
    ) -> Result<Self, GeometryError> {
        if !point.coords.iter().all(|v| v.is_finite()) {
            return Err(GeometryError::NonFinite {
                what: "plane point",
            });
        }
        let normal = unit_direction(normal, "plane normal")?;
        Ok(Self {
            offset: normal.dot(&point.coords),
            normal,
        })
    }

    /// The plane through three points, normal `(b − a) × (c − a)`; collinear points are an error.
    pub fn from_points(
        a: Point3<f64>,
        b: Point3<f64>,
        c: Point3<f64>,
    ) -> Result<Self, GeometryError> {
        Self::from_point_normal(a, (b - a).cross(&(c - a)))
    }

    /// Signed distance `n · p − d` (positive on the normal's side).
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        self.normal.dot(&p.coords) - self.offset
    }

    /// Orthogonal projection `p − (n · p − d) n` of a point onto the plane.
    pub fn project(&self, p: &Point3<f64>) -> Point3<f64> {
        p - self.normal.into_inner() * self.signed_distance(p)
    }

    /// The same plane expressed in another frame: `pose` maps this plane's frame into it.
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        let normal = pose.rotation * self.normal;
        let point = pose * Point3::from(self.normal.into_inner() * self.offset);
        Self {
            offset: normal.dot(&point.coords),
            normal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_and_projection() {
        let p = Plane::from_point_normal(Point3::new(0.0, 0.0, 1.0), Vector3::new(0.0, 0.0, 2.0))
            .unwrap();
        assert!((p.signed_distance(&Point3::new(3.0, 4.0, 3.0)) - 2.0).abs() < 1e-12);
        let q = p.project(&Point3::new(3.0, 4.0, -1.0));
        assert!((q - Point3::new(3.0, 4.0, 1.0)).norm() < 1e-12);
    }

    #[test]
    fn degenerate_inputs_are_errors() {
        assert!(Plane::from_point_normal(Point3::origin(), Vector3::zeros()).is_err());
        assert!(Plane::from_points(
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(2.0, 0.0, 0.0)
        )
        .is_err());
        assert!(Plane::from_point_normal(Point3::new(f64::NAN, 0.0, 0.0), Vector3::z()).is_err());
    }

    #[test]
    fn transform_moves_plane() {
        let p = Plane::from_point_normal(Point3::origin(), Vector3::z()).unwrap();
        let pose = Isometry3::translation(0.0, 0.0, 2.0);
        let q = p.transformed(&pose);
        assert!((q.signed_distance(&Point3::new(0.0, 0.0, 2.0))).abs() < 1e-12);
    }
}

//! The single place where nalgebra values become parry3d's glam-based types and back.
//! parry3d-f64 0.31 works in `glamx::DPose3` / `glam::DVec3`; everything else in jamb
//! speaks nalgebra.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::math::{Pose, Vector};

/// nalgebra isometry → parry pose.
pub fn to_parry_pose(pose: &Isometry3<f64>) -> Pose {
    Pose::from(*pose)
}

/// parry pose → nalgebra isometry.
pub fn from_parry_pose(pose: &Pose) -> Isometry3<f64> {
    Isometry3::from(*pose)
}

/// nalgebra vector → parry vector.
pub fn to_parry_vector(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// parry vector (or point) → nalgebra point.
pub fn point_from_parry(v: &Vector) -> Point3<f64> {
    Point3::new(v.x, v.y, v.z)
}

/// parry vector → nalgebra vector.
pub fn vector_from_parry(v: &Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::isometry_from_xyz_rpy;

    #[test]
    fn pose_round_trip() {
        let p = isometry_from_xyz_rpy([0.1, 0.2, -0.3], [0.5, -0.1, 2.0]);
        let back = from_parry_pose(&to_parry_pose(&p));
        assert!((p.to_homogeneous() - back.to_homogeneous()).abs().max() < 1e-12);
        let v = Vector3::new(1.0, -2.0, 3.0);
        assert_eq!(vector_from_parry(&to_parry_vector(&v)), v);
    }
}

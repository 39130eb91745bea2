//! Rigid transforms as 4x4 row-major matrices, and the pose error that IK drives to zero.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};

use super::GeometryError;

/// Builds an isometry from a row-major 4x4 homogeneous matrix `[[R t],[0 0 0 1]]`.
///
/// The rotation block must be orthonormal with determinant +1 to within `1e-6`, and the
/// last row must be `[0 0 0 1]`; it is then re-orthonormalised so the result is exact.
pub fn isometry_from_row_major(m: &[[f64; 4]; 4]) -> Result<Isometry3<f64>, GeometryError> {
    if m.iter().flatten().any(|v| !v.is_finite()) {
        return Err(GeometryError::NonFinite { what: "4x4 matrix" });
    }
    let last = m[3];
    if last[0].abs() > 1e-9
        || last[1].abs() > 1e-9
        || last[2].abs() > 1e-9
        || (last[3] - 1.0).abs() > 1e-9
    {
        return Err(GeometryError::NotRigid {
            reason: format!("last row is {last:?}, expected [0, 0, 0, 1]"),
        });
    }
    let r = Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    );
    let orthonormality = (r.transpose() * r - Matrix3::identity()).abs().max();
    if orthonormality > 1e-6 || r.determinant() < 0.0 {
        return Err(GeometryError::NotRigid {
            reason: format!("rotation block is not orthonormal (|RᵀR − I| = {orthonormality:.2e}) or is a reflection"),
        });
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&r));
    Ok(Isometry3::from_parts(
        Translation3::new(m[0][3], m[1][3], m[2][3]),
        rotation,
    ))
}

/// The row-major 4x4 homogeneous matrix of an isometry.
pub fn isometry_to_row_major(pose: &Isometry3<f64>) -> [[f64; 4]; 4] {
    let h = pose.to_homogeneous();
    let mut out = [[0.0; 4]; 4];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = h[(r, c)];
        }
    }
    out
}

/// The 6-D error `[p* − p; log(R* Rᵀ)]` from `current` to `target`, both in the same frame.
///
/// The angular part is the rotation vector (axis · angle, angle in `[0, π]`) that rotates
/// `current` onto `target` when applied on the left, so for a small joint step
/// `J · dq ≈ error` with `J` the geometric Jacobian in that frame.
pub fn pose_error(current: &Isometry3<f64>, target: &Isometry3<f64>) -> Vector6<f64> {
    let dp = target.translation.vector - current.translation.vector;
    let dr = (target.rotation * current.rotation.inverse()).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Euclidean distance between the origins of two poses.
pub fn translation_distance(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    (a.translation.vector - b.translation.vector).norm()
}

/// The angle (radians, in `[0, π]`) of the rotation between two orientations.
pub fn rotation_distance(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    a.angle_to(b)
}

/// A unit vector from a raw direction, refusing NaN and (near) zero length.
pub fn unit_direction(
    v: Vector3<f64>,
    what: &'static str,
) -> Result<nalgebra::Unit<Vector3<f64>>, GeometryError> {
    if !v.iter().all(|x| x.is_finite()) {
        return Err(GeometryError::NonFinite { what });
    }
    nalgebra::Unit::try_new(v, 1e-12).ok_or(GeometryError::ZeroDirection { what })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::isometry_from_xyz_rpy;

    #[test]
    fn row_major_round_trip() {
        let p = isometry_from_xyz_rpy([0.1, -0.2, 0.3], [0.4, -0.5, 0.6]);
        let m = isometry_to_row_major(&p);
        let q = isometry_from_row_major(&m).unwrap();
        assert!((p.to_homogeneous() - q.to_homogeneous()).abs().max() < 1e-12);
        assert!((m[0][3] - 0.1).abs() < 1e-15 && (m[2][3] - 0.3).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_matrices() {
        let mut m = isometry_to_row_major(&Isometry3::identity());
        m[0][0] = 2.0;
        assert!(matches!(
            isometry_from_row_major(&m),
            Err(GeometryError::NotRigid { .. })
        ));
        let mut m = isometry_to_row_major(&Isometry3::identity());
        m[1][2] = f64::NAN;
        assert!(matches!(
            isometry_from_row_major(&m),
            Err(GeometryError::NonFinite { .. })
        ));
        let mut m = isometry_to_row_major(&Isometry3::identity());
        m[0][0] = -1.0; // reflection
        assert!(isometry_from_row_major(&m).is_err());
        let mut m = isometry_to_row_major(&Isometry3::identity());
        m[3][0] = 1.0;
        assert!(isometry_from_row_major(&m).is_err());
    }

    #[test]
    fn pose_error_matches_small_motion() {
        let a = isometry_from_xyz_rpy([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]);
        let b = isometry_from_xyz_rpy([0.1, 0.0, 0.0], [0.0, 0.0, 0.2]);
        let e = pose_error(&a, &b);
        assert!((e[0] - 0.1).abs() < 1e-12 && (e[5] - 0.2).abs() < 1e-12);
        assert!(e[1].abs() < 1e-12 && e[3].abs() < 1e-12);
    }
}

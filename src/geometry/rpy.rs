//! Roll-pitch-yaw angles as URDF and ROS use them: fixed axes X, then Y, then Z,
//! so `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// `R = Rz(yaw) · Ry(pitch) · Rx(roll)` (URDF `<origin rpy>`).
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(roll, pitch, yaw)
}

/// Inverse of [`rotation_from_rpy`]: `(roll, pitch, yaw)` with pitch in `[-π/2, π/2]`.
///
/// At gimbal lock (|pitch| = π/2) roll is set to 0 and yaw carries the whole rotation about Z.
pub fn rpy_from_rotation(rotation: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    let m = rotation.to_rotation_matrix();
    let m = m.matrix();
    // m = Rz(y) Ry(p) Rx(r): m[(2,0)] = -sin p, m[(2,1)] = cos p sin r, m[(2,2)] = cos p cos r,
    // m[(1,0)] = sin y cos p, m[(0,0)] = cos y cos p.
    let sp = (-m[(2, 0)]).clamp(-1.0, 1.0);
    let pitch = sp.asin();
    if sp.abs() > 1.0 - 1e-12 {
        // Gimbal lock: only yaw - sign(sp)·roll is defined; choose roll = 0.
        let yaw = (-m[(0, 1)]).atan2(m[(1, 1)]);
        (0.0, pitch, yaw)
    } else {
        let roll = m[(2, 1)].atan2(m[(2, 2)]);
        let yaw = m[(1, 0)].atan2(m[(0, 0)]);
        (roll, pitch, yaw)
    }
}

/// The rigid transform of a URDF `<origin xyz rpy>`: `x ↦ R(rpy)·x + xyz`.
pub fn isometry_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(Vector3::from(xyz)),
        rotation_from_rpy(rpy[0], rpy[1], rpy[2]),
    )
}

/// Convenience for rotation matrices: RPY of a [`Rotation3`].
pub fn rpy_from_matrix(rotation: &Rotation3<f64>) -> (f64, f64, f64) {
    rpy_from_rotation(&UnitQuaternion::from_rotation_matrix(rotation))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rpy_round_trip() {
        for &(r, p, y) in &[
            (0.1, -0.4, 2.0),
            (-3.0, 1.2, -0.5),
            (0.0, 0.0, 0.0),
            (1.0, -1.5, 3.1),
        ] {
            let q = rotation_from_rpy(r, p, y);
            let (r2, p2, y2) = rpy_from_rotation(&q);
            let q2 = rotation_from_rpy(r2, p2, y2);
            assert!(q.angle_to(&q2) < 1e-12, "{r} {p} {y} -> {r2} {p2} {y2}");
            assert!((r - r2).abs() < 1e-9 && (p - p2).abs() < 1e-9 && (y - y2).abs() < 1e-9);
        }
    }

    #[test]
    fn rpy_is_fixed_axis_xyz() {
        let q = rotation_from_rpy(0.3, 0.2, 0.1);
        let expected = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1)
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.2)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.3);
        assert!(q.angle_to(&expected) < 1e-12);
    }

    #[test]
    fn gimbal_lock_round_trips_as_rotation() {
        let q = rotation_from_rpy(0.7, FRAC_PI_2, -0.2);
        let (r, p, y) = rpy_from_rotation(&q);
        assert!(q.angle_to(&rotation_from_rpy(r, p, y)) < 1e-9);
    }
}

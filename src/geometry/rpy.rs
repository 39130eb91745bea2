//! Roll-pitch-yaw angles as URDF and ROS use them: fixed axes X, then Y, then Z,
//! so `R = Rz(yaw) · Ry(pitch) · Rx(roll)`. Only the forward direction lives here: reading
//! angles back is nalgebra's `UnitQuaternion::euler_angles` (same convention).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// `R = Rz(yaw) · Ry(pitch) · Rx(roll)` (URDF `<origin rpy>`).
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(roll, pitch, yaw)
}

/// The rigid transform of a URDF `<origin xyz rpy>`: `x ↦ R(rpy)·x + xyz`.
pub fn isometry_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(Vector3::from(xyz)),
        rotation_from_rpy(rpy[0], rpy[1], rpy[2]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_is_fixed_axis_xyz() {
        let q = rotation_from_rpy(0.3, 0.2, 0.1);
        let expected = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1)
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.2)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.3);
        assert!(q.angle_to(&expected) < 1e-12);
    }
}

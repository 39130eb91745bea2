//! TSRs from a learned kinematic model (thesis ch. 6): a revolute model (centre, axis,
//! radius) gives the hinge frame, a prismatic model (origin, direction) the drawer frame.
//!
//! The model alone does not say which way opens; the pull direction (world frame, towards
//! the robot, e.g. the handle's observed motion or the palm's approach reversed) does. The
//! region frame follows the handle convention of [`super::door_regions`]: `z` away from the
//! robot, and for a hinge `x` along the axis. `Tw_e` is the current end-effector pose in that
//! frame, so the hand keeps its grasp while the region moves it.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use super::door_regions::{drawer_regions, hinged_door_regions, OpeningRegions};
use super::error::ManipulationError;
use crate::learning::ArticulationModel;

/// Regions that open the mechanism the model describes by `amount` further from the current
/// end-effector pose `t0_e` (metres for a prismatic model, radians for a revolute one).
pub fn regions_from_model(
    model: &ArticulationModel,
    t0_e: &Isometry3<f64>,
    pull: &Vector3<f64>,
    amount: f64,
) -> Result<OpeningRegions, ManipulationError> {
    let pull = unit(pull, "pull direction")?;
    let hand = t0_e.translation.vector;
    match model {
        ArticulationModel::Prismatic { direction, .. } => {
            let mut u = unit(direction, "prismatic direction")?;
            if u.dot(&pull) < 0.0 {
                u = -u;
            }
            let frame = frame_from_xz(&any_perpendicular(&u), &(-u), &hand);
            drawer_regions(frame, frame.inverse() * t0_e, amount)
        }
        ArticulationModel::Revolute {
            center,
            axis,
            radius,
            ..
        } => {
            if !radius.is_finite() || *radius <= 0.0 {
                return Err(ManipulationError::BadParameter(format!(
                    "revolute radius {radius}"
                )));
            }
            let a = unit(axis, "revolute axis")?;
            let on_axis = center + a * (hand - center).dot(&a);
            let radial = hand - on_axis;
            let radial_u = unit(&radial, "handle offset from the hinge")?;
            // z ⊥ axis and ⊥ the door leaf, pointing away from the robot.
            let mut z = a.cross(&radial_u);
            if z.dot(&pull) > 0.0 {
                z = -z;
            }
            let frame = frame_from_xz(&a, &z, &on_axis);
            hinged_door_regions(frame, frame.inverse() * t0_e, amount)
        }
        ArticulationModel::Rigid { .. } => Err(ManipulationError::BadParameter(
            "a rigid model has no opening motion".into(),
        )),
    }
}

/// A frame with axes `x` and `z` (orthogonalised, `z` kept) at `origin`.
fn frame_from_xz(x: &Vector3<f64>, z: &Vector3<f64>, origin: &Vector3<f64>) -> Isometry3<f64> {
    let z = z.normalize();
    let x = (x - z * x.dot(&z)).normalize();
    let y = z.cross(&x);
    let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
    Isometry3::from_parts(
        Translation3::from(*origin),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// A unit vector perpendicular to `u`, as close to world up as possible.
fn any_perpendicular(u: &Vector3<f64>) -> Vector3<f64> {
    let up = Vector3::z();
    let p = up - u * up.dot(u);
    if p.norm() > 1e-6 {
        p.normalize()
    } else {
        (Vector3::x() - u * u.x).normalize()
    }
}

fn unit(v: &Vector3<f64>, what: &str) -> Result<Vector3<f64>, ManipulationError> {
    if !v.iter().all(|c| c.is_finite()) {
        return Err(ManipulationError::NonFinite(format!(
            "{what} is not finite"
        )));
    }
    let n = v.norm();
    if n < 1e-9 {
        return Err(ManipulationError::BadParameter(format!("{what} is zero")));
    }
    Ok(v / n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    #[test]
    fn revolute_model_regions_sweep_the_learned_circle() {
        let center = Vector3::new(1.0, 0.4, 0.0);
        let model = ArticulationModel::Revolute {
            center,
            axis: Vector3::z(),
            radius: 0.7,
            reference: -Vector3::y(),
        };
        // Handle 0.7 m from the hinge along −y, robot at the origin pulling along −x.
        let hand = Isometry3::translation(1.0, -0.3, 0.9);
        let r = regions_from_model(&model, &hand, &-Vector3::x(), 1.2).unwrap();
        assert!(r.constraint.distance(&hand) < 1e-12);
        let [lo, hi] = r.goal.bounds()[3];
        assert_eq!(lo, hi);
        let end = r.goal.pose_at(&Vector6::new(0.0, 0.0, 0.0, lo, 0.0, 0.0));
        let p = end.translation.vector;
        // Still on the circle at the handle's height, and swung towards the robot.
        assert!(((p - Vector3::new(center.x, center.y, 0.9)).norm() - 0.7).abs() < 1e-9);
        assert!((p.z - 0.9).abs() < 1e-9);
        assert!(p.x < 1.0 - 0.5, "{p:?}");
    }

    #[test]
    fn prismatic_model_regions_pull_along_the_direction() {
        let model = ArticulationModel::Prismatic {
            origin: Vector3::new(1.0, 0.0, 0.5),
            direction: Vector3::x(),
        };
        let hand = Isometry3::translation(1.0, 0.0, 0.5);
        let r = regions_from_model(&model, &hand, &-Vector3::x(), 0.3).unwrap();
        let end = r.goal.pose_at(&Vector6::new(0.0, 0.0, -0.3, 0.0, 0.0, 0.0));
        assert!((end.translation.vector - Vector3::new(0.7, 0.0, 0.5)).norm() < 1e-12);
        assert!(regions_from_model(&model, &hand, &Vector3::zeros(), 0.3).is_err());
    }
}

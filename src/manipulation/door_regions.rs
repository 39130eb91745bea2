//! The thesis's TSR formulations of opening a drawer (5.3.2.4) and a hinged door (5.3.2.5),
//! each as a path constraint (the whole motion) and a goal region (the end of it).
//!
//! Handle frame convention (the thesis's): `z` points into the door (away from the robot),
//! so pulling is along `−z`; for a hinged door `x` is along the hinge axis.

use nalgebra::Isometry3;

use super::error::ManipulationError;
use super::tsr::{Bounds, Tsr};

/// A path constraint and the goal region at its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpeningRegions {
    pub constraint: Tsr,
    pub goal: Tsr,
}

/// Drawer: `T0_w` the initial handle pose in the world (odometry) frame, `Tw_e` the end
/// effector relative to the handle, opening distance `d ≥ 0`:
/// constraint `z ∈ [−d, 0]`, goal `z = −d`, every other coordinate fixed at 0.
pub fn drawer_regions(
    handle: Isometry3<f64>,
    tw_e: Isometry3<f64>,
    distance: f64,
) -> Result<OpeningRegions, ManipulationError> {
    if !distance.is_finite() || distance < 0.0 {
        return Err(ManipulationError::BadParameter(format!(
            "opening distance must be finite and ≥ 0, got {distance}"
        )));
    }
    let mut constraint: Bounds = [[0.0, 0.0]; 6];
    constraint[2] = [-distance, 0.0];
    let mut goal: Bounds = [[0.0, 0.0]; 6];
    goal[2] = [-distance, -distance];
    Ok(OpeningRegions {
        constraint: Tsr::new(handle, tw_e, constraint)?,
        goal: Tsr::new(handle, tw_e, goal)?,
    })
}

/// Hinged door: `T0_w` on the hinge axis with the orientation of the initial handle frame
/// (`x` along the hinge), `Tw_e` the end effector relative to it, opening angle `φ ≥ 0`.
/// With the handle to the right of the hinge (`Tw_e.y < 0`) the door opens by positive
/// roll, `roll ∈ [0, φ]`, goal `roll = φ`; to the left (`Tw_e.y > 0`) by negative roll,
/// `roll ∈ [−φ, 0]`, goal `roll = −φ`. Both open towards `−z`, towards the robot.
pub fn hinged_door_regions(
    hinge: Isometry3<f64>,
    tw_e: Isometry3<f64>,
    angle: f64,
) -> Result<OpeningRegions, ManipulationError> {
    if !angle.is_finite() || !(0.0..=std::f64::consts::PI).contains(&angle) {
        return Err(ManipulationError::BadParameter(format!(
            "opening angle must be in [0, π], got {angle}"
        )));
    }
    let y = tw_e.translation.vector.y;
    if !y.is_finite() || y.abs() < 1e-6 {
        return Err(ManipulationError::BadParameter(format!(
            "the handle must be off the hinge axis (Tw_e.y = {y})"
        )));
    }
    let mut constraint: Bounds = [[0.0, 0.0]; 6];
    let mut goal: Bounds = [[0.0, 0.0]; 6];
    if y < 0.0 {
        constraint[3] = [0.0, angle];
        goal[3] = [angle, angle];
    } else {
        constraint[3] = [-angle, 0.0];
        goal[3] = [-angle, -angle];
    }
    Ok(OpeningRegions {
        constraint: Tsr::new(hinge, tw_e, constraint)?,
        goal: Tsr::new(hinge, tw_e, goal)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    #[test]
    fn drawer_goal_is_d_along_minus_z() {
        let handle = Isometry3::translation(1.0, 0.0, 0.5);
        let r = drawer_regions(handle, Isometry3::identity(), 0.3).unwrap();
        let end = handle * Isometry3::translation(0.0, 0.0, -0.3);
        assert!(r.goal.distance(&end) < 1e-12);
        assert!(
            r.constraint
                .distance(&(handle * Isometry3::translation(0.0, 0.0, -0.1)))
                < 1e-12
        );
        assert!(
            (r.constraint
                .distance(&(handle * Isometry3::translation(0.0, 0.02, -0.1)))
                - 0.02)
                .abs()
                < 1e-12
        );
        assert!(drawer_regions(handle, Isometry3::identity(), -1.0).is_err());
    }

    #[test]
    fn door_sign_follows_the_handle_side() {
        let hinge = Isometry3::identity();
        let right =
            hinged_door_regions(hinge, Isometry3::translation(0.0, -0.7, 0.0), 1.0).unwrap();
        let left = hinged_door_regions(hinge, Isometry3::translation(0.0, 0.7, 0.0), 1.0).unwrap();
        assert_eq!(right.constraint.bounds()[3], [0.0, 1.0]);
        assert_eq!(left.constraint.bounds()[3], [-1.0, 0.0]);
        // Both open towards −z.
        for r in [right, left] {
            let end = r.goal.pose_at(&Vector6::new(
                0.0,
                0.0,
                0.0,
                r.goal.bounds()[3][0],
                0.0,
                0.0,
            ));
            assert!(end.translation.vector.z < -0.5);
        }
        assert!(hinged_door_regions(hinge, Isometry3::identity(), 1.0).is_err());
    }
}

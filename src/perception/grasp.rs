//! From door normal and handle centroid to the end-effector grasp pose (thesis 5.1.2).
//!
//! The handle frame sits at the handle centroid with, in `odom` (z up): `z` along the door
//! normal projected onto the floor plane, pointing into the door, and `x` vertical. With the
//! projected normal `a = (a_x, a_y, 0)/|…|` its rotation is
//! `R = [x y z] = [(0,0,1) (a_y,−a_x,0) (a_x,a_y,0)]`. The grasp pose is the handle frame
//! moved back along its `z` by the standoff (7 cm) and, for a horizontal handle, rolled 90°
//! about its `z` so the fingers close across the bar.

use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};
use serde::{Deserialize, Serialize};

use super::detection::BoundingBox;
use super::error::{PerceptionError, Result};

/// Distance of the grasp pose in front of the handle (thesis: 7 cm).
pub const GRASP_STANDOFF: f64 = 0.07;

/// A door normal whose horizontal part is shorter than this (i.e. more than 60° from the
/// floor plane) cannot belong to a vertical door; the camera pose is probably wrong.
pub const MIN_HORIZONTAL_NORMAL: f64 = 0.5;

/// How a handle bar runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HandleOrientation {
    /// Wider than tall.
    Horizontal,
    /// Taller than (or as tall as) wide.
    Vertical,
}

impl HandleOrientation {
    /// Thesis 4.2.3: horizontal when the detector box is wider than tall.
    pub fn from_box(bbox: &BoundingBox) -> Self {
        if bbox.width() > bbox.height() {
            Self::Horizontal
        } else {
            Self::Vertical
        }
    }
}

/// The normal oriented away from the camera at `camera`, i.e. with `n·(c − camera) > 0`
/// for a surface point `c` (thesis Fig. 5.7: "into the door").
pub fn normal_away_from_camera(
    normal: Unit<Vector3<f64>>,
    surface_point: &Point3<f64>,
    camera: &Point3<f64>,
) -> Unit<Vector3<f64>> {
    if normal.dot(&(surface_point - camera)) < 0.0 {
        -normal
    } else {
        normal
    }
}

/// The handle frame in `odom` from the handle centroid and the door normal, both in `odom`.
///
/// Errors: the normal is nearly vertical ([`MIN_HORIZONTAL_NORMAL`]) or not finite.
pub fn handle_frame(centroid: &Point3<f64>, normal: &Unit<Vector3<f64>>) -> Result<Isometry3<f64>> {
    let horizontal = Vector3::new(normal.x, normal.y, 0.0);
    let len = horizontal.norm();
    let long_enough = len >= MIN_HORIZONTAL_NORMAL; // false for NaN
    if !long_enough || !centroid.coords.iter().all(|c| c.is_finite()) {
        return Err(PerceptionError::VerticalNormal(normal.z));
    }
    let a = horizontal / len;
    let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        Vector3::z(),
        Vector3::new(a.y, -a.x, 0.0),
        a,
    ]));
    Ok(Isometry3::from_parts(
        Translation3::from(centroid.coords),
        UnitQuaternion::from_rotation_matrix(&rotation),
    ))
}

/// The grasp pose from the handle frame: `G = H · Trans(0, 0, −standoff) · Rot_z(90° if horizontal)`.
pub fn grasp_pose(
    handle: &Isometry3<f64>,
    orientation: HandleOrientation,
    standoff: f64,
) -> Isometry3<f64> {
    let back = Isometry3::translation(0.0, 0.0, -standoff);
    let roll = match orientation {
        HandleOrientation::Horizontal => {
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2)
        }
        HandleOrientation::Vertical => UnitQuaternion::identity(),
    };
    handle * back * Isometry3::from_parts(Translation3::identity(), roll)
}

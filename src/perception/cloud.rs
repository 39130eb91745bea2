//! The organized point cloud perception works on is the robot interface's
//! [`OrganizedCloud`]: a camera frame goes into the pipeline as it is, and PCD files and
//! synthetic frames build the same type. Keeping the grid lets a detector's pixel box select
//! its 3-D points directly (thesis 4.2.3, `index = y·width + x`). This file adds the helpers
//! over `f64` point sets (ROIs, inliers) the algorithms share.

use nalgebra::Point3;

pub use crate::robot::interface::cloud::{finite_point, CloudShapeError, OrganizedCloud, Rgb};

use super::error::{PerceptionError, Result};

/// Whether all three coordinates are finite (PCL's `isFinite`).
#[inline]
pub fn is_finite(p: &Point3<f64>) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

/// Centroid `(1/n) Σ p` of a non-empty point set.
pub fn centroid(points: &[Point3<f64>], stage: &'static str) -> Result<Point3<f64>> {
    if points.is_empty() {
        return Err(PerceptionError::TooFewPoints {
            stage,
            got: 0,
            need: 1,
        });
    }
    let sum = points
        .iter()
        .fold(nalgebra::Vector3::zeros(), |acc, p| acc + p.coords);
    Ok(Point3::from(sum / points.len() as f64))
}

/// The cloud's colours as an image of its grid (what the detector looks at), `None` when
/// the cloud has no colours.
pub fn colour_image(cloud: &OrganizedCloud) -> Option<image::RgbImage> {
    let data = cloud.colours()?.iter().flatten().copied().collect();
    image::RgbImage::from_raw(cloud.width() as u32, cloud.height() as u32, data)
}

//! The organized point cloud an RGB-D camera produces: a `width × height` grid of points in
//! the camera frame, NaN where the sensor returned nothing, with the colour of each pixel and
//! the camera's pose. Keeping the grid lets a detector's pixel box select its 3-D points
//! directly (thesis 4.2.3, `index = y·width + x`).

use nalgebra::{Isometry3, Point3};

use super::error::{PerceptionError, Result};

/// One RGB colour.
pub type Rgb = [u8; 3];

/// An organized (image-shaped) point cloud.
///
/// Points are expressed in the cloud's own frame, whose origin is the camera's optical centre;
/// `sensor_pose` places that frame in `odom` (z up, the floor is z = 0's plane). An unorganized
/// cloud is stored with `height == 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct OrganizedCloud {
    width: usize,
    height: usize,
    points: Vec<Point3<f64>>,
    colors: Option<Vec<Rgb>>,
    /// Pose of the cloud's frame in `odom` (PCD `VIEWPOINT`).
    pub sensor_pose: Isometry3<f64>,
}

impl OrganizedCloud {
    /// Builds a cloud, checking that the buffers match `width × height`.
    pub fn new(
        width: usize,
        height: usize,
        points: Vec<Point3<f64>>,
        colors: Option<Vec<Rgb>>,
        sensor_pose: Isometry3<f64>,
    ) -> Result<Self> {
        if width.checked_mul(height) != Some(points.len()) {
            return Err(PerceptionError::Shape(format!(
                "{width}x{height} grid but {} points",
                points.len()
            )));
        }
        if let Some(c) = &colors {
            if c.len() != points.len() {
                return Err(PerceptionError::Shape(format!(
                    "{} points but {} colours",
                    points.len(),
                    c.len()
                )));
            }
        }
        Ok(Self {
            width,
            height,
            points,
            colors,
            sensor_pose,
        })
    }

    /// An unorganized cloud (`height == 1`).
    pub fn unorganized(points: Vec<Point3<f64>>, sensor_pose: Isometry3<f64>) -> Self {
        let width = points.len();
        Self {
            width,
            height: 1,
            points,
            colors: None,
            sensor_pose,
        }
    }

    /// Grid width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Grid height in pixels (1 for an unorganized cloud).
    pub fn height(&self) -> usize {
        self.height
    }

    /// Whether the cloud keeps the image grid (PCL's `isOrganized`).
    pub fn is_organized(&self) -> bool {
        self.height > 1
    }

    /// All points, row-major (`index = y·width + x`); missing points are NaN.
    pub fn points(&self) -> &[Point3<f64>] {
        &self.points
    }

    /// Per-point colours, if the cloud has them.
    pub fn colors(&self) -> Option<&[Rgb]> {
        self.colors.as_deref()
    }

    /// The point at pixel `(x, y)`.
    pub fn at(&self, x: usize, y: usize) -> Option<&Point3<f64>> {
        if x < self.width && y < self.height {
            self.points.get(y * self.width + x)
        } else {
            None
        }
    }

    /// Number of grid cells (finite or not).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid has no cells.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Number of finite points.
    pub fn finite_count(&self) -> usize {
        self.points.iter().filter(|p| is_finite(p)).count()
    }
}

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

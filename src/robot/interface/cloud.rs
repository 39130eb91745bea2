//! The organized point cloud of jamb: one point per pixel, NaN where the sensor had no
//! return, with the aligned colours, the sensor pose and, for camera frames, the intrinsics.
//! The robot interface returns it in a [`CameraFrame`](super::CameraFrame) and perception's
//! algorithms take it as it is, so a frame is never copied between the two.

use nalgebra::{Isometry3, Point3};

/// One RGB colour.
pub type Rgb = [u8; 3];

/// Pinhole intrinsics of a `width × height` image: pixel `(u, v)` looks along
/// `((u − cx)/fx, (v − cy)/fy, 1)` in the optical frame.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CameraIntrinsics {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
}

impl CameraIntrinsics {
    /// The Xtion-class head camera of the HSR at VGA resolution.
    pub fn hsr_head() -> Self {
        CameraIntrinsics {
            width: 640,
            height: 480,
            fx: 537.4,
            fy: 537.4,
            cx: 319.5,
            cy: 239.5,
        }
    }

    /// Number of pixels.
    pub fn pixel_count(&self) -> usize {
        self.width as usize * self.height as usize
    }
}

/// Buffers that do not make a `width × height` cloud.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct CloudShapeError(pub String);

/// An organized (image-shaped) point cloud: row-major, `points[y · width + x]` in the cloud's
/// own frame (a camera's optical frame), `[NaN; 3]` for no return; `sensor_pose` places that
/// frame in `odom` (so `sensor_pose * p` is a point in `odom`). An unorganized cloud is stored
/// with `height == 1`.
///
/// Points are stored as `f32` because that is what every source delivers: depth cameras,
/// ROS 2 `PointCloud2` (`FLOAT32` fields), PCD files (`F` 4) and the simulator's renderer,
/// which rounds to the sensor's precision. A 640×480 frame is then 3.7 MB, not 7.4 MB, and
/// the accessors widen each point exactly to `f64`, the precision all of perception computes
/// in, so a camera frame gives the same numbers as a copy into `f64` points would. Clouds
/// built from `f64` points ([`from_points`](Self::from_points): synthetic frames, tests,
/// `F64` PCD fields) are rounded to `f32` (about 0.06 µm at 1 m).
///
/// The intrinsics are optional: a camera frame has them, but a PCD file or a cloud built from
/// points does not, and no perception algorithm needs them (they work on the pixel grid).
#[derive(Debug, Clone, PartialEq)]
pub struct OrganizedCloud {
    width: usize,
    height: usize,
    points: Vec<[f32; 3]>,
    colours: Option<Vec<Rgb>>,
    intrinsics: Option<CameraIntrinsics>,
    /// Pose of the cloud's frame in `odom` (the camera pose; PCD `VIEWPOINT`).
    pub sensor_pose: Isometry3<f64>,
}

/// The point widened to `f64`, if all three coordinates are finite (PCL's `isFinite`).
#[inline]
pub fn finite_point(p: &[f32; 3]) -> Option<Point3<f64>> {
    if p[0].is_finite() && p[1].is_finite() && p[2].is_finite() {
        Some(Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
    } else {
        None
    }
}

impl OrganizedCloud {
    /// Builds a cloud, checking that the buffers match `width × height`.
    pub fn new(
        width: usize,
        height: usize,
        points: Vec<[f32; 3]>,
        colours: Option<Vec<Rgb>>,
        sensor_pose: Isometry3<f64>,
    ) -> Result<Self, CloudShapeError> {
        if width.checked_mul(height) != Some(points.len()) {
            return Err(CloudShapeError(format!(
                "{width}x{height} grid but {} points",
                points.len()
            )));
        }
        if let Some(c) = &colours {
            if c.len() != points.len() {
                return Err(CloudShapeError(format!(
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
            colours,
            intrinsics: None,
            sensor_pose,
        })
    }

    /// Builds a cloud from `f64` points, rounding them to the stored `f32`.
    pub fn from_points(
        width: usize,
        height: usize,
        points: &[Point3<f64>],
        colours: Option<Vec<Rgb>>,
        sensor_pose: Isometry3<f64>,
    ) -> Result<Self, CloudShapeError> {
        let points = points
            .iter()
            .map(|p| [p.x as f32, p.y as f32, p.z as f32])
            .collect();
        Self::new(width, height, points, colours, sensor_pose)
    }

    /// An unorganized cloud (`height == 1`) of `f64` points, rounded to `f32`.
    pub fn unorganized(points: &[Point3<f64>], sensor_pose: Isometry3<f64>) -> Self {
        Self::from_points(points.len(), 1, points, None, sensor_pose)
            .expect("a 1-row grid fits any number of points")
    }

    /// The cloud with the intrinsics of the camera that took it, which must be of its size.
    pub fn with_intrinsics(mut self, k: CameraIntrinsics) -> Result<Self, CloudShapeError> {
        if (k.width as usize, k.height as usize) != (self.width, self.height) {
            return Err(CloudShapeError(format!(
                "{}x{} intrinsics for a {}x{} cloud",
                k.width, k.height, self.width, self.height
            )));
        }
        self.intrinsics = Some(k);
        Ok(self)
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

    /// All points as stored, row-major (`index = y·width + x`); missing points are NaN.
    pub fn points(&self) -> &[[f32; 3]] {
        &self.points
    }

    /// Per-point colours, if the cloud has them.
    pub fn colours(&self) -> Option<&[Rgb]> {
        self.colours.as_deref()
    }

    /// The intrinsics of the camera that took the cloud, if it came from one.
    pub fn intrinsics(&self) -> Option<CameraIntrinsics> {
        self.intrinsics
    }

    /// The finite point at pixel `(x, y)` in `f64`, or `None` for no return or a pixel
    /// outside the grid.
    pub fn point(&self, x: usize, y: usize) -> Option<Point3<f64>> {
        if x < self.width && y < self.height {
            finite_point(&self.points[y * self.width + x])
        } else {
            None
        }
    }

    /// The finite points in `f64`, row-major.
    pub fn finite_points(&self) -> impl Iterator<Item = Point3<f64>> + '_ {
        self.points.iter().filter_map(finite_point)
    }

    /// Number of grid cells (finite or not).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid has no cells.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Number of finite points (pixels with a return).
    pub fn finite_count(&self) -> usize {
        self.finite_points().count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_by_pixel_with_nan_for_no_return() {
        let k = CameraIntrinsics {
            width: 2,
            height: 1,
            fx: 1.0,
            fy: 1.0,
            cx: 0.5,
            cy: 0.0,
        };
        let cloud = OrganizedCloud::new(
            2,
            1,
            vec![[0.1, 0.2, 1.0], [f32::NAN; 3]],
            Some(vec![[0; 3]; 2]),
            Isometry3::identity(),
        )
        .unwrap()
        .with_intrinsics(k)
        .unwrap();
        assert_eq!(cloud.finite_count(), 1);
        assert_eq!(cloud.point(0, 0).unwrap().x, 0.1f32 as f64);
        assert!(cloud.point(1, 0).is_none());
        assert!(cloud.point(2, 0).is_none());
        assert_eq!(cloud.intrinsics(), Some(k));
        assert_eq!(CameraIntrinsics::hsr_head().pixel_count(), 640 * 480);
    }

    #[test]
    fn shapes_are_checked() {
        let pose = Isometry3::identity();
        assert!(OrganizedCloud::new(2, 2, vec![[0.0; 3]; 3], None, pose).is_err());
        assert!(OrganizedCloud::new(1, 2, vec![[0.0; 3]; 2], Some(vec![[0; 3]]), pose).is_err());
        let cloud = OrganizedCloud::new(1, 2, vec![[0.0; 3]; 2], None, pose).unwrap();
        assert!(cloud.with_intrinsics(CameraIntrinsics::hsr_head()).is_err());
    }
}

//! The organized point cloud a depth camera produces: one point per pixel, NaN where the
//! sensor had no return, with the aligned colour, the intrinsics and the camera pose.

use nalgebra::{Isometry3, Point3};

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

/// An organized cloud: row-major, `points[v * width + u]` in the camera's optical frame,
/// `[NaN; 3]` for no return; `colours` has the same layout; `camera_pose` is the optical
/// frame in `odom` (so `camera_pose * p` is a point in `odom`).
#[derive(Debug, Clone, PartialEq)]
pub struct OrganizedCloud {
    pub width: u32,
    pub height: u32,
    pub points: Vec<[f32; 3]>,
    pub colours: Vec<[u8; 3]>,
    pub intrinsics: CameraIntrinsics,
    pub camera_pose: Isometry3<f64>,
}

impl OrganizedCloud {
    /// The point at pixel `(u, v)`, or `None` for no return or a pixel outside the image.
    pub fn point(&self, u: u32, v: u32) -> Option<Point3<f64>> {
        if u >= self.width || v >= self.height {
            return None;
        }
        let p = self.points[(v * self.width + u) as usize];
        if p[0].is_finite() {
            Some(Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
        } else {
            None
        }
    }

    /// Number of pixels with a return.
    pub fn valid_count(&self) -> usize {
        self.points.iter().filter(|p| p[0].is_finite()).count()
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
        let cloud = OrganizedCloud {
            width: 2,
            height: 1,
            points: vec![[0.1, 0.2, 1.0], [f32::NAN; 3]],
            colours: vec![[0; 3]; 2],
            intrinsics: k,
            camera_pose: Isometry3::identity(),
        };
        assert_eq!(cloud.valid_count(), 1);
        assert!(cloud.point(0, 0).is_some());
        assert!(cloud.point(1, 0).is_none());
        assert!(cloud.point(2, 0).is_none());
        assert_eq!(CameraIntrinsics::hsr_head().pixel_count(), 640 * 480);
    }
}

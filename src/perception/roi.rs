//! Region of interest by pixel box (thesis 4.2.3, PCL's ExtractIndices): the points of an
//! organized cloud whose pixel `(x, y)` lies inside a detector box,
//! `P_ROI = { p_j | j = y·width + x, x_min ≤ x ≤ x_max, y_min ≤ y ≤ y_max }`,
//! with non-finite points dropped.

use nalgebra::Point3;

use super::cloud::{finite_point, OrganizedCloud};
use super::error::{PerceptionError, Result};

/// A box of pixels, corners inclusive, in the cloud's image grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelBox {
    /// Left column.
    pub x_min: i64,
    /// Top row.
    pub y_min: i64,
    /// Right column (inclusive).
    pub x_max: i64,
    /// Bottom row (inclusive).
    pub y_max: i64,
}

impl PixelBox {
    /// The pixels covered by a continuous box `[x1, x2) × [y1, y2)` in pixel units (what a
    /// detector returns): every pixel whose centre lies inside it.
    pub fn covering(x1: f64, y1: f64, x2: f64, y2: f64) -> Self {
        Self {
            x_min: (x1 - 0.5).ceil() as i64,
            y_min: (y1 - 0.5).ceil() as i64,
            x_max: (x2 - 0.5).ceil() as i64 - 1,
            y_max: (y2 - 0.5).ceil() as i64 - 1,
        }
    }

    /// Width in pixels (0 if empty).
    pub fn width(&self) -> i64 {
        (self.x_max - self.x_min + 1).max(0)
    }

    /// The box cut to `cloud`'s grid: `(x_min, y_min, x_max, y_max)`, corners inclusive.
    ///
    /// Errors: the box misses the grid.
    pub fn clip_to(&self, cloud: &OrganizedCloud) -> Result<(usize, usize, usize, usize)> {
        let (w, h) = (cloud.width() as i64, cloud.height() as i64);
        let x0 = self.x_min.max(0);
        let y0 = self.y_min.max(0);
        let x1 = self.x_max.min(w - 1);
        let y1 = self.y_max.min(h - 1);
        if x0 > x1 || y0 > y1 {
            return Err(PerceptionError::BoxOutsideCloud {
                x_min: self.x_min,
                y_min: self.y_min,
                x_max: self.x_max,
                y_max: self.y_max,
                width: cloud.width(),
                height: cloud.height(),
            });
        }
        Ok((x0 as usize, y0 as usize, x1 as usize, y1 as usize))
    }

    /// Height in pixels (0 if empty).
    pub fn height(&self) -> i64 {
        (self.y_max - self.y_min + 1).max(0)
    }
}

/// The finite points of `cloud` inside `bbox`, taking every `stride`-th pixel in each
/// direction (`stride = 1` is the thesis's filter; a larger stride thins a big door box before
/// the k-nearest-neighbour filter, keeping the box's extent).
///
/// Errors: the box misses the grid, `stride == 0`, or no finite point is inside.
pub fn extract_roi(
    cloud: &OrganizedCloud,
    bbox: &PixelBox,
    stride: usize,
) -> Result<Vec<Point3<f64>>> {
    let mut out = Vec::new();
    extract_roi_into(cloud, bbox, stride, &mut out)?;
    Ok(out)
}

/// [`extract_roi`] into a caller-owned buffer (cleared first), so a frame loop reuses memory.
pub fn extract_roi_into(
    cloud: &OrganizedCloud,
    bbox: &PixelBox,
    stride: usize,
    out: &mut Vec<Point3<f64>>,
) -> Result<()> {
    out.clear();
    if stride == 0 {
        return Err(PerceptionError::InvalidParameter {
            name: "stride",
            reason: "must be at least 1".into(),
        });
    }
    let (x0, y0, x1, y1) = bbox.clip_to(cloud)?;
    let points = cloud.points();
    let width = cloud.width();
    for y in (y0..=y1).step_by(stride) {
        let row = &points[y * width..(y + 1) * width];
        out.extend(row[x0..=x1].iter().step_by(stride).filter_map(finite_point));
    }
    if out.is_empty() {
        return Err(PerceptionError::TooFewPoints {
            stage: "ROI extraction",
            got: 0,
            need: 1,
        });
    }
    Ok(())
}

/// The stride that brings a `box_w × box_h` box to at most `max_points` samples:
/// the smallest `s ≥ 1` with `⌈w/s⌉·⌈h/s⌉ ≤ max_points`.
pub fn stride_for_budget(box_w: i64, box_h: i64, max_points: usize) -> usize {
    let (w, h) = (box_w.max(1) as usize, box_h.max(1) as usize);
    let max_points = max_points.max(1);
    let mut s = 1;
    while w.div_ceil(s) * h.div_ceil(s) > max_points {
        s += 1;
    }
    s
}

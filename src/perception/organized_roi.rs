//! A region of interest that keeps the image grid: the finite points of a pixel box (as
//! [`extract_roi`](super::roi::extract_roi) returns them, row-major), together with the grid
//! cell of each, so the filters can use image neighbourhoods as 3-D neighbourhoods
//! ([`organized_knn`](super::organized_knn)).

use nalgebra::Point3;

use super::cloud::OrganizedCloud;
use super::error::{PerceptionError, Result};
use super::roi::PixelBox;

/// Coordinates given to grid cells without a finite point: far enough that no distance to
/// them is ever among a point's nearest, small enough that squared distances stay finite.
pub(crate) const MISSING: f64 = 1e150;

/// The points of a pixel box on their (possibly strided) grid.
#[derive(Debug, Clone)]
pub struct OrganizedRoi {
    cols: usize,
    rows: usize,
    /// Per grid cell, row-major; [`MISSING`] where the pixel had no finite point.
    xs: Vec<f64>,
    ys: Vec<f64>,
    zs: Vec<f64>,
    /// The finite points, row-major (the order of `extract_roi`).
    points: Vec<Point3<f64>>,
    /// `cells[i]` is the grid cell of `points[i]`.
    cells: Vec<u32>,
}

impl OrganizedRoi {
    /// The finite points of `cloud` inside `bbox`, every `stride`-th pixel in each direction.
    ///
    /// Errors: the box misses the grid, `stride == 0`, or no finite point is inside.
    pub fn extract(cloud: &OrganizedCloud, bbox: &PixelBox, stride: usize) -> Result<Self> {
        if stride == 0 {
            return Err(PerceptionError::InvalidParameter {
                name: "stride",
                reason: "must be at least 1".into(),
            });
        }
        let (x0, y0, x1, y1) = bbox.clip_to(cloud)?;
        let cols = (x1 - x0) / stride + 1;
        let rows = (y1 - y0) / stride + 1;
        let cells_total = cols * rows;
        if cells_total > u32::MAX as usize {
            return Err(PerceptionError::InvalidParameter {
                name: "bbox",
                reason: "more than u32::MAX pixels".into(),
            });
        }
        let mut roi = Self {
            cols,
            rows,
            xs: Vec::with_capacity(cells_total),
            ys: Vec::with_capacity(cells_total),
            zs: Vec::with_capacity(cells_total),
            points: Vec::with_capacity(cells_total),
            cells: Vec::with_capacity(cells_total),
        };
        let width = cloud.width();
        let all = cloud.points();
        for y in (y0..=y1).step_by(stride) {
            let row = &all[y * width + x0..=y * width + x1];
            for p in row.iter().step_by(stride) {
                let cell = roi.xs.len() as u32;
                match super::cloud::finite_point(p) {
                    Some(q) => {
                        roi.xs.push(q.x);
                        roi.ys.push(q.y);
                        roi.zs.push(q.z);
                        roi.points.push(q);
                        roi.cells.push(cell);
                    }
                    None => {
                        roi.xs.push(MISSING);
                        roi.ys.push(MISSING);
                        roi.zs.push(MISSING);
                    }
                }
            }
        }
        if roi.points.is_empty() {
            return Err(PerceptionError::TooFewPoints {
                stage: "ROI extraction",
                got: 0,
                need: 1,
            });
        }
        Ok(roi)
    }

    /// The finite points, row-major.
    pub fn points(&self) -> &[Point3<f64>] {
        &self.points
    }

    /// Number of finite points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there is no finite point (never, by construction).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Grid columns and rows.
    pub fn grid_size(&self) -> (usize, usize) {
        (self.cols, self.rows)
    }

    /// Grid column and row of point `i`.
    pub fn cell_of(&self, i: usize) -> (usize, usize) {
        let c = self.cells[i] as usize;
        (c % self.cols, c / self.cols)
    }

    /// The grid's coordinates, row-major, [`MISSING`] where there is no point.
    pub(crate) fn grid(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.xs, &self.ys, &self.zs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::roi::extract_roi;
    use nalgebra::Isometry3;

    fn cloud() -> OrganizedCloud {
        let (w, h) = (7, 5);
        let points: Vec<Point3<f64>> = (0..w * h)
            .map(|i| {
                if i % 4 == 1 {
                    Point3::new(f64::NAN, 0.0, 0.0)
                } else {
                    Point3::new((i % w) as f64, (i / w) as f64, 1.0)
                }
            })
            .collect();
        OrganizedCloud::from_points(w, h, &points, None, Isometry3::identity()).unwrap()
    }

    #[test]
    fn points_match_the_flat_roi_and_know_their_cells() {
        let cloud = cloud();
        for stride in 1..4 {
            let bbox = PixelBox {
                x_min: 1,
                y_min: 0,
                x_max: 5,
                y_max: 4,
            };
            let roi = OrganizedRoi::extract(&cloud, &bbox, stride).unwrap();
            assert_eq!(roi.points(), extract_roi(&cloud, &bbox, stride).unwrap());
            for (i, p) in roi.points().iter().enumerate() {
                let (c, r) = roi.cell_of(i);
                assert_eq!(p.x as usize, 1 + c * stride);
                assert_eq!(p.y as usize, r * stride);
            }
        }
    }

    #[test]
    fn bad_boxes_and_strides_are_errors() {
        let cloud = cloud();
        let outside = PixelBox {
            x_min: 10,
            y_min: 0,
            x_max: 12,
            y_max: 2,
        };
        assert!(OrganizedRoi::extract(&cloud, &outside, 1).is_err());
        let inside = PixelBox {
            x_min: 0,
            y_min: 0,
            x_max: 2,
            y_max: 2,
        };
        assert!(OrganizedRoi::extract(&cloud, &inside, 0).is_err());
    }
}

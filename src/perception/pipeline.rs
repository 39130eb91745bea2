//! Algorithm 5.2 of the thesis: from one organized RGB-D frame and its detections to a grasp
//! pose for every handle in view.
//!
//! For each box: ROI → statistical outlier removal → (doors) voxel downsampling. A door-class
//! box gives the RANSAC plane's normal (flipped away from the camera) and the centroid of its
//! inliers. A handle box gives its orientation from the box's aspect, and its points are the
//! denoised ROI's points in front of the RANSAC plane (the door surface around the handle) by
//! more than `handle_min_offset`, kept to their largest Euclidean cluster; their centroid is the handle position. Each
//! handle is assigned to the door whose box contains the handle box's centre (the smallest
//! such box; otherwise the door with the nearest centroid), and its handle frame and grasp
//! pose are built in `odom` with that door's normal. A handle with no door uses the normal of
//! its own RANSAC plane.
//!
//! Choices beyond the thesis, for speed, accuracy or robustness, all configurable: large
//! door boxes are sampled with a pixel stride so at most `max_door_roi_points` enter the
//! k-nearest-neighbour filter (RANSAC needs thousands of points, not a hundred thousand);
//! the door plane is then refitted by least squares on every pixel of the box within the
//! RANSAC threshold of it (`door_refit_passes`), so the normal has the precision of the whole
//! box; the nearest neighbours of the filter come from image neighbourhoods
//! ([`organized_knn`](super::organized_knn), exact); and the handle points are taken from the
//! denoised ROI (not the raw one) and reduced to their largest cluster, so flying pixels do
//! not pull the centroid.

use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Point3, Unit, Vector3};

use super::cloud::{centroid, OrganizedCloud};
use super::clustering::{euclidean_clusters, ClusterParams};
use super::detection::Detection;
use super::error::{PerceptionError, Result};
use super::grasp::{
    grasp_pose, handle_frame, normal_away_from_camera, HandleOrientation, GRASP_STANDOFF,
};
use super::organized_roi::OrganizedRoi;
use super::outlier_removal::{remove_statistical_outliers_organized, OutlierRemovalParams};
use super::plane::{Plane, ScatterSums};
use super::ransac_plane::{ransac_plane, RansacParams};
use super::roi::{stride_for_budget, PixelBox};
use super::voxel_grid::voxel_downsample;

/// Parameters of the whole pipeline (defaults follow the thesis where it gives numbers).
#[derive(Debug, Clone, PartialEq)]
pub struct PipelineParams {
    /// Statistical outlier removal (thesis: k = 50, α = 1).
    pub outlier_removal: OutlierRemovalParams,
    /// Voxel side for door ROIs (thesis: 15 mm).
    pub voxel_leaf: f64,
    /// RANSAC for door planes.
    pub door_ransac: RansacParams,
    /// RANSAC for the door surface inside a handle box.
    pub handle_ransac: RansacParams,
    /// Clustering of the handle points.
    pub handle_cluster: ClusterParams,
    /// Door boxes are strided down to at most this many pixels.
    pub max_door_roi_points: usize,
    /// Least-squares refits of the door plane on every pixel of its box within the RANSAC
    /// threshold (0: keep RANSAC's refit on the downsampled inliers).
    pub door_refit_passes: usize,
    /// Fewer handle points than this is "no handle found".
    pub min_handle_points: usize,
    /// Handle points stand at least this far in front of the door surface (metres); it keeps
    /// depth noise of the surface itself out of the handle.
    pub handle_min_offset: f64,
    /// Grasp standoff along the handle frame's z (thesis: 7 cm).
    pub grasp_standoff: f64,
}

impl Default for PipelineParams {
    fn default() -> Self {
        Self {
            outlier_removal: OutlierRemovalParams::default(),
            voxel_leaf: 0.015,
            door_ransac: RansacParams::default(),
            handle_ransac: RansacParams::default(),
            handle_cluster: ClusterParams {
                tolerance: 0.02,
                min_size: 1,
                max_size: usize::MAX,
            },
            max_door_roi_points: 8192,
            door_refit_passes: 2,
            min_handle_points: 10,
            handle_min_offset: 0.02,
            grasp_standoff: GRASP_STANDOFF,
        }
    }
}

/// A door found in the frame. Positions in the cloud's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct DoorEstimate {
    /// Index of its detection.
    pub detection: usize,
    /// Detector class (door, cabinet door, ...).
    pub class: String,
    /// Unit plane normal, pointing away from the camera.
    pub normal: Unit<Vector3<f64>>,
    /// Centroid of the plane's inliers.
    pub centroid: Point3<f64>,
    /// Number of the plane's inliers: the box's pixels of the final refit, or RANSAC's
    /// downsampled inliers when there is no refit.
    pub inliers: usize,
}

/// A handle found in the frame, with its grasp pose.
#[derive(Debug, Clone, PartialEq)]
pub struct HandleEstimate {
    /// Index of its detection.
    pub detection: usize,
    /// From the box's aspect.
    pub orientation: HandleOrientation,
    /// Centroid of the handle points, in the cloud's frame (the thesis's handle position).
    pub centroid: Point3<f64>,
    /// Where the fingers should close: the centroid moved along the door normal to half the
    /// handle's thickness behind its front surface (the grip axis of a bar, the centre of a
    /// knob), in the cloud's frame. The visible points lie on the handle's front, so the
    /// centroid alone stops the hand short by up to the handle's radius.
    pub grip: Point3<f64>,
    /// Number of handle points.
    pub points: usize,
    /// Index into the doors list of the door it belongs to, if any.
    pub door: Option<usize>,
    /// Handle frame in `odom`.
    pub frame_odom: Isometry3<f64>,
    /// Grasp pose in `odom`.
    pub grasp_odom: Isometry3<f64>,
    /// Grasp pose in the cloud's frame.
    pub grasp: Isometry3<f64>,
}

/// A detection that produced no door or handle, and why.
#[derive(Debug)]
pub struct Skipped {
    /// Index of the detection.
    pub detection: usize,
    /// The reason.
    pub error: PerceptionError,
}

/// Time spent in each stage, summed over all boxes of the frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimings {
    /// ROI extraction.
    pub roi: Duration,
    /// Statistical outlier removal.
    pub outlier_removal: Duration,
    /// Voxel-grid downsampling.
    pub downsample: Duration,
    /// RANSAC plane fits.
    pub ransac: Duration,
    /// Least-squares refits of door planes on the full box.
    pub refit: Duration,
    /// Handle point extraction (plane outliers, clustering, centroid).
    pub handle_points: Duration,
    /// Door assignment, handle frames and grasp poses.
    pub grasp: Duration,
    /// The whole call.
    pub total: Duration,
}

impl StageTimings {
    /// `(name, duration)` for every stage, `total` last.
    pub fn stages(&self) -> [(&'static str, Duration); 8] {
        [
            ("roi", self.roi),
            ("outlier_removal", self.outlier_removal),
            ("downsample", self.downsample),
            ("ransac", self.ransac),
            ("refit", self.refit),
            ("handle_points", self.handle_points),
            ("grasp", self.grasp),
            ("total", self.total),
        ]
    }
}

/// What the pipeline found in one frame.
#[derive(Debug)]
pub struct FrameEstimate {
    /// Doors, in detection order.
    pub doors: Vec<DoorEstimate>,
    /// Handles, in detection order; one grasp pose each.
    pub handles: Vec<HandleEstimate>,
    /// Detections that gave nothing, with the reason.
    pub skipped: Vec<Skipped>,
    /// Stage times.
    pub timings: StageTimings,
}

struct HandleObservation {
    detection: usize,
    orientation: HandleOrientation,
    centroid: Point3<f64>,
    grip: Point3<f64>,
    points: usize,
    own_normal: Unit<Vector3<f64>>,
}

/// Runs Algorithm 5.2 on one frame.
///
/// Errors: the cloud has no finite point, or parameters are invalid. Problems with single
/// detections (a box with no points, a degenerate plane, no handle points) are reported in
/// [`FrameEstimate::skipped`] and do not stop the others.
pub fn estimate_grasps(
    cloud: &OrganizedCloud,
    detections: &[Detection],
    params: &PipelineParams,
) -> Result<FrameEstimate> {
    let start = Instant::now();
    if cloud.finite_points().next().is_none() {
        return Err(PerceptionError::TooFewPoints {
            stage: "cloud",
            got: 0,
            need: 1,
        });
    }
    if params.max_door_roi_points == 0 {
        return Err(PerceptionError::InvalidParameter {
            name: "max_door_roi_points",
            reason: "must be at least 1".into(),
        });
    }
    let camera = Point3::origin();
    let mut t = StageTimings::default();
    let mut doors = Vec::new();
    let mut observed = Vec::new();
    let mut skipped = Vec::new();
    for (index, det) in detections.iter().enumerate() {
        let outcome = if det.is_handle() {
            observe_handle(cloud, det, index, params, &camera, &mut t).map(|h| observed.push(h))
        } else {
            observe_door(cloud, det, index, params, &camera, &mut t).map(|d| doors.push(d))
        };
        if let Err(error) = outcome {
            skipped.push(Skipped {
                detection: index,
                error,
            });
        }
    }

    let t0 = Instant::now();
    let odom_from_cloud = cloud.sensor_pose;
    let mut handles = Vec::new();
    for h in observed {
        let door = assign_door(&detections[h.detection], &h.centroid, &doors, detections);
        let normal = door.map(|d| doors[d].normal).unwrap_or(h.own_normal);
        let centroid_odom = odom_from_cloud * h.grip;
        let normal_odom = Unit::new_normalize(odom_from_cloud.rotation * normal.into_inner());
        match handle_frame(&centroid_odom, &normal_odom) {
            Ok(frame_odom) => {
                let grasp_odom = grasp_pose(&frame_odom, h.orientation, params.grasp_standoff);
                handles.push(HandleEstimate {
                    detection: h.detection,
                    orientation: h.orientation,
                    centroid: h.centroid,
                    grip: h.grip,
                    points: h.points,
                    door,
                    frame_odom,
                    grasp_odom,
                    grasp: odom_from_cloud.inverse() * grasp_odom,
                });
            }
            Err(error) => skipped.push(Skipped {
                detection: h.detection,
                error,
            }),
        }
    }
    skipped.sort_by_key(|s| s.detection);
    t.grasp += t0.elapsed();
    t.total = start.elapsed();
    Ok(FrameEstimate {
        doors,
        handles,
        skipped,
        timings: t,
    })
}

fn observe_door(
    cloud: &OrganizedCloud,
    det: &Detection,
    index: usize,
    params: &PipelineParams,
    camera: &Point3<f64>,
    t: &mut StageTimings,
) -> Result<DoorEstimate> {
    let t0 = Instant::now();
    let pixels = det.bbox.pixels();
    let stride = stride_for_budget(pixels.width(), pixels.height(), params.max_door_roi_points);
    let roi = OrganizedRoi::extract(cloud, &pixels, stride)?;
    let t1 = Instant::now();
    t.roi += t1 - t0;
    let denoised = remove_statistical_outliers_organized(&roi, &params.outlier_removal)?;
    let t2 = Instant::now();
    t.outlier_removal += t2 - t1;
    let filtered = voxel_downsample(&denoised, params.voxel_leaf)?;
    let t3 = Instant::now();
    t.downsample += t3 - t2;
    let fit = ransac_plane(&filtered, &params.door_ransac)?;
    let inliers: Vec<Point3<f64>> = fit.inliers.iter().map(|&i| filtered[i]).collect();
    let mut c = centroid(&inliers, "door plane inliers")?;
    let mut plane = fit.plane;
    let mut count = inliers.len();
    let t4 = Instant::now();
    t.ransac += t4 - t3;
    for _ in 0..params.door_refit_passes {
        let sums = plane_band_sums(
            cloud,
            &pixels,
            &plane,
            &c,
            params.door_ransac.distance_threshold,
        );
        // A box whose pixels no longer support the plane keeps the last good one.
        let (Ok(refined), Some(centre)) = (sums.fit(), sums.centroid()) else {
            break;
        };
        (plane, c, count) = (refined, centre, sums.count());
    }
    t.refit += t4.elapsed();
    Ok(DoorEstimate {
        detection: index,
        class: det.class.clone(),
        normal: normal_away_from_camera(plane.normal, &c, camera),
        centroid: c,
        inliers: count,
    })
}

/// The scatter sums of every finite pixel of `pixels` within `delta` of `plane`.
fn plane_band_sums(
    cloud: &OrganizedCloud,
    pixels: &PixelBox,
    plane: &Plane,
    near: &Point3<f64>,
    delta: f64,
) -> ScatterSums {
    let mut sums = ScatterSums::around(*near);
    let Ok((x0, y0, x1, y1)) = pixels.clip_to(cloud) else {
        return sums;
    };
    let (width, all) = (cloud.width(), cloud.points());
    for y in y0..=y1 {
        let row = &all[y * width + x0..=y * width + x1];
        for p in row.iter().filter_map(super::cloud::finite_point) {
            if plane.signed_distance(&p).abs() <= delta {
                sums.add(&p);
            }
        }
    }
    sums
}

fn observe_handle(
    cloud: &OrganizedCloud,
    det: &Detection,
    index: usize,
    params: &PipelineParams,
    camera: &Point3<f64>,
    t: &mut StageTimings,
) -> Result<HandleObservation> {
    let t0 = Instant::now();
    let roi = OrganizedRoi::extract(cloud, &det.bbox.pixels(), 1)?;
    let t1 = Instant::now();
    t.roi += t1 - t0;
    let denoised = remove_statistical_outliers_organized(&roi, &params.outlier_removal)?;
    let t2 = Instant::now();
    t.outlier_removal += t2 - t1;
    let fit = ransac_plane(&denoised, &params.handle_ransac)?;
    let t3 = Instant::now();
    t.ransac += t3 - t2;
    // Orient the plane towards the camera: handle points lie in front of the door surface.
    let mut plane = fit.plane;
    let towards_camera = plane.signed_distance(camera);
    if towards_camera < 0.0 {
        plane = plane.flipped();
    }
    let delta = params
        .handle_ransac
        .distance_threshold
        .max(params.handle_min_offset);
    let candidates: Vec<Point3<f64>> = fit
        .outliers(denoised.len())
        .into_iter()
        .map(|i| denoised[i])
        .filter(|p| plane.signed_distance(p) > delta)
        .collect();
    let too_few = |got| PerceptionError::TooFewPoints {
        stage: "handle points (in front of the door surface)",
        got,
        need: params.min_handle_points,
    };
    if candidates.len() < params.min_handle_points.max(1) {
        return Err(too_few(candidates.len()));
    }
    let clusters = euclidean_clusters(&candidates, &params.handle_cluster)?;
    let largest = clusters.first().map(Vec::as_slice).unwrap_or(&[]);
    if largest.len() < params.min_handle_points.max(1) {
        return Err(too_few(largest.len()));
    }
    let handle: Vec<Point3<f64>> = largest.iter().map(|&i| candidates[i]).collect();
    let c = centroid(&handle, "handle points")?;
    let grip = grip_point(&handle, &c, &plane);
    t.handle_points += t3.elapsed();
    Ok(HandleObservation {
        detection: index,
        orientation: HandleOrientation::from_box(&det.bbox),
        centroid: c,
        grip,
        points: handle.len(),
        own_normal: -plane.normal,
    })
}

/// The grip point of a handle (see [`HandleEstimate::grip`]): the handle's thickness is
/// the 2–98 % spread of its points across their longest in-plane direction, and the point
/// is the centroid moved to `front − thickness / 2` along the plane normal `n` (towards
/// the camera), never behind the centroid's own depth by more than that.
fn grip_point(points: &[Point3<f64>], c: &Point3<f64>, plane: &super::plane::Plane) -> Point3<f64> {
    let n = plane.normal.into_inner();
    let front = points
        .iter()
        .map(|p| plane.signed_distance(p))
        .fold(f64::NEG_INFINITY, f64::max);
    // In-plane principal direction of the points: the handle's long axis.
    let mut cov = nalgebra::Matrix3::zeros();
    for p in points {
        let d = p - c;
        let d = d - n * d.dot(&n);
        cov += d * d.transpose();
    }
    let eig = cov.symmetric_eigen();
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let long = eig.eigenvectors.column(order[0]).into_owned();
    let across = n
        .cross(&long)
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::zeros);
    let mut spread: Vec<f64> = points.iter().map(|p| (p - c).dot(&across)).collect();
    spread.sort_by(f64::total_cmp);
    let at = |q: f64| spread[((spread.len() - 1) as f64 * q).round() as usize];
    let thickness = if spread.len() >= 5 {
        at(0.98) - at(0.02)
    } else {
        0.0
    };
    let depth = (front - thickness / 2.0).min(plane.signed_distance(c));
    c - n * (plane.signed_distance(c) - depth)
}

/// The door a handle belongs to: among doors whose box contains the handle box's centre, the
/// smallest box; if none contains it, the door with the nearest centroid.
fn assign_door(
    handle: &Detection,
    handle_centroid: &Point3<f64>,
    doors: &[DoorEstimate],
    detections: &[Detection],
) -> Option<usize> {
    let (u, v) = handle.bbox.center();
    let containing = doors
        .iter()
        .enumerate()
        .filter(|(_, d)| detections[d.detection].bbox.contains(u, v))
        .min_by(|(_, a), (_, b)| {
            detections[a.detection]
                .bbox
                .area()
                .total_cmp(&detections[b.detection].bbox.area())
        })
        .map(|(i, _)| i);
    containing.or_else(|| {
        doors
            .iter()
            .enumerate()
            .min_by(|(_, a), (_, b)| {
                (a.centroid - handle_centroid)
                    .norm()
                    .total_cmp(&(b.centroid - handle_centroid).norm())
            })
            .map(|(i, _)| i)
    })
}

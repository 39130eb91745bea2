//! A detector that needs no trained model: doors and handles from the organized cloud alone.
//! Handles are what stands a few centimetres proud of a vertical plane, so the detector
//! fits the dominant vertical planes (RANSAC, gravity from the camera pose), takes the points
//! just in front of each, clusters them, keeps handle-sized clusters, and reports each as a
//! handle box with the surrounding stretch of its plane as a door box. It cannot tell door
//! classes apart (every door box is class `door`), which is why a trained detector is
//! preferred when one is configured; it is the fallback for robots without one and a
//! model-free cross-check.

use nalgebra::{Point3, Vector3};

use super::cloud::OrganizedCloud;
use super::clustering::{euclidean_clusters, ClusterParams};
use super::detection::{BoundingBox, Detection, DEFAULT_CLASSES, HANDLE_CLASS};
use super::error::{PerceptionError, Result};
use super::ransac_plane::{ransac_plane, RansacParams};

/// Parameters of the geometric detector.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometricDetectorParams {
    /// Every `stride`-th pixel in each direction is used (1 = all).
    pub stride: usize,
    /// At most this many planes are extracted.
    pub max_planes: usize,
    /// RANSAC of each plane.
    pub plane: RansacParams,
    /// A plane needs this many (strided) inliers.
    pub min_plane_points: usize,
    /// A plane counts as vertical when its normal is within this angle of horizontal (rad).
    pub vertical_tolerance: f64,
    /// Handle points stand this far in front of their plane (m, `[min, max]`).
    pub handle_offset: [f64; 2],
    /// Largest gap between points of one handle (m).
    pub cluster_tolerance: f64,
    /// Extent of a handle cluster's longest side (m, `[min, max]`).
    pub handle_extent: [f64; 2],
    /// A handle cluster needs this many (strided) points.
    pub min_handle_points: usize,
    /// Height of a handle above the floor (m, `[min, max]`).
    pub handle_height: [f64; 2],
    /// The door box covers plane inliers within this distance of the handle (m).
    pub door_radius: f64,
    /// The handle box is grown by this fraction of its size (at least `min_margin_px`), so
    /// it holds some door surface around the bar as a trained detector's box does.
    pub box_margin: f64,
    /// Smallest margin (pixels).
    pub min_margin_px: f64,
}

impl Default for GeometricDetectorParams {
    fn default() -> Self {
        Self {
            stride: 3,
            max_planes: 6,
            plane: RansacParams {
                distance_threshold: 0.012,
                ..RansacParams::default()
            },
            min_plane_points: 300,
            vertical_tolerance: 12f64.to_radians(),
            handle_offset: [0.015, 0.12],
            cluster_tolerance: 0.03,
            handle_extent: [0.04, 0.45],
            min_handle_points: 6,
            handle_height: [0.15, 1.9],
            door_radius: 0.6,
            box_margin: 0.4,
            min_margin_px: 6.0,
        }
    }
}

/// One sampled pixel: its image position, and its point in `odom`.
struct Sample {
    u: usize,
    v: usize,
    p: Point3<f64>,
}

struct VerticalPlane {
    /// Unit normal pointing towards the camera.
    normal: Vector3<f64>,
    d: f64,
    inliers: Vec<usize>,
}

impl VerticalPlane {
    fn distance(&self, p: &Point3<f64>) -> f64 {
        self.normal.dot(&p.coords) + self.d
    }
}

/// Detects handles and the doors around them in one organized frame. Boxes are in the
/// cloud's pixels, the best-supported handle first.
///
/// Errors: an unorganized cloud, no finite point, or invalid parameters.
pub fn detect_geometric(
    cloud: &OrganizedCloud,
    params: &GeometricDetectorParams,
) -> Result<Vec<Detection>> {
    if !cloud.is_organized() {
        return Err(PerceptionError::Shape(
            "the geometric detector needs an organized cloud".into(),
        ));
    }
    if params.stride == 0 || params.max_planes == 0 {
        return Err(PerceptionError::InvalidParameter {
            name: "stride",
            reason: "stride and max_planes must be at least 1".into(),
        });
    }
    let samples = sample(cloud, params.stride);
    if samples.is_empty() {
        return Err(PerceptionError::TooFewPoints {
            stage: "geometric detector",
            got: 0,
            need: 1,
        });
    }
    let camera = Point3::from(cloud.sensor_pose.translation.vector);
    let planes = vertical_planes(&samples, &camera, params)?;
    let mut handles: Vec<(Detection, Detection)> = Vec::new();
    for plane in &planes {
        for (handle, door) in handles_on(&samples, plane, cloud, params)? {
            if handles.iter().any(|(h, _)| h.bbox.iou(&handle.bbox) > 0.3) {
                continue;
            }
            handles.push((handle, door));
        }
    }
    handles.sort_by(|a, b| b.0.score.total_cmp(&a.0.score));
    let mut out = Vec::with_capacity(handles.len() * 2);
    for (handle, door) in handles {
        out.push(handle);
        out.push(door);
    }
    Ok(out)
}

fn sample(cloud: &OrganizedCloud, stride: usize) -> Vec<Sample> {
    let mut samples = Vec::new();
    for v in (0..cloud.height()).step_by(stride) {
        for u in (0..cloud.width()).step_by(stride) {
            if let Some(p) = cloud.point(u, v) {
                samples.push(Sample {
                    u,
                    v,
                    p: cloud.sensor_pose * p,
                });
            }
        }
    }
    samples
}

/// Peels planes off the samples by RANSAC, keeping the vertical ones.
fn vertical_planes(
    samples: &[Sample],
    camera: &Point3<f64>,
    params: &GeometricDetectorParams,
) -> Result<Vec<VerticalPlane>> {
    let mut remaining: Vec<usize> = (0..samples.len()).collect();
    let mut planes = Vec::new();
    let mut points = Vec::with_capacity(samples.len());
    for round in 0..params.max_planes {
        if remaining.len() < params.min_plane_points {
            break;
        }
        points.clear();
        points.extend(remaining.iter().map(|&i| samples[i].p));
        let ransac = RansacParams {
            seed: params.plane.seed.wrapping_add(round as u64),
            ..params.plane
        };
        let fit = ransac_plane(&points, &ransac)?;
        if fit.inliers.len() < params.min_plane_points {
            break;
        }
        let inliers: Vec<usize> = fit.inliers.iter().map(|&k| remaining[k]).collect();
        let n = fit.plane.normal.into_inner();
        if n.z.abs() < params.vertical_tolerance.sin() {
            let (mut normal, mut d) = (n, fit.plane.d);
            if normal.dot(&camera.coords) + d < 0.0 {
                normal = -normal;
                d = -d;
            }
            planes.push(VerticalPlane { normal, d, inliers });
        }
        let mut is_inlier = vec![false; remaining.len()];
        for &k in &fit.inliers {
            is_inlier[k] = true;
        }
        let mut k = 0;
        remaining.retain(|_| {
            let keep = !is_inlier[k];
            k += 1;
            keep
        });
    }
    Ok(planes)
}

/// Handle-sized clusters in front of one plane, each with its door box.
fn handles_on(
    samples: &[Sample],
    plane: &VerticalPlane,
    cloud: &OrganizedCloud,
    params: &GeometricDetectorParams,
) -> Result<Vec<(Detection, Detection)>> {
    let [near, far] = params.handle_offset;
    let [low, high] = params.handle_height;
    let candidates: Vec<usize> = (0..samples.len())
        .filter(|&i| {
            let p = &samples[i].p;
            let off = plane.distance(p);
            off >= near && off <= far && p.z >= low && p.z <= high
        })
        .collect();
    if candidates.len() < params.min_handle_points {
        return Ok(Vec::new());
    }
    let points: Vec<Point3<f64>> = candidates.iter().map(|&i| samples[i].p).collect();
    let clusters = euclidean_clusters(
        &points,
        &ClusterParams {
            tolerance: params.cluster_tolerance,
            min_size: params.min_handle_points,
            max_size: usize::MAX,
        },
    )?;
    let (w, h) = (cloud.width() as f64, cloud.height() as f64);
    let stride = params.stride as f64;
    let mut found = Vec::new();
    for cluster in clusters {
        let members: Vec<&Sample> = cluster.iter().map(|&k| &samples[candidates[k]]).collect();
        let (lo, hi) = extent(members.iter().map(|s| &s.p));
        let size = hi - lo;
        let longest = size.x.max(size.y).max(size.z);
        if longest < params.handle_extent[0] || longest > params.handle_extent[1] {
            continue;
        }
        let centre = Point3::from((lo.coords + hi.coords) / 2.0);
        // A handle is backed by its plane: the surface must exist right behind it.
        let backed = plane
            .inliers
            .iter()
            .filter(|&&i| (samples[i].p - centre).norm() < 0.25)
            .count();
        if backed < params.min_handle_points {
            continue;
        }
        let bbox = pixel_box(members.iter().map(|s| (s.u, s.v)), stride);
        let handle_box = bbox
            .grown(params.box_margin, params.min_margin_px)
            .clipped(w, h);
        let door_pixels = plane
            .inliers
            .iter()
            .map(|&i| &samples[i])
            .filter(|s| (s.p - centre).norm() < params.door_radius)
            .map(|s| (s.u, s.v));
        let door_box = pixel_box(door_pixels, stride).clipped(w, h);
        let score = (members.len() as f64 / (members.len() as f64 + 20.0)).clamp(0.05, 0.95);
        found.push((
            Detection {
                class_id: 1,
                class: HANDLE_CLASS.to_string(),
                score,
                bbox: handle_box,
            },
            Detection {
                class_id: 0,
                class: DEFAULT_CLASSES[0].to_string(),
                score: score * 0.9,
                bbox: door_box,
            },
        ));
    }
    Ok(found)
}

fn extent<'a>(points: impl Iterator<Item = &'a Point3<f64>>) -> (Point3<f64>, Point3<f64>) {
    let mut lo = Point3::from(Vector3::repeat(f64::INFINITY));
    let mut hi = Point3::from(Vector3::repeat(f64::NEG_INFINITY));
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

/// The box covering the sampled pixels, each standing for a `stride × stride` cell.
fn pixel_box(pixels: impl Iterator<Item = (usize, usize)>, stride: f64) -> BoundingBox {
    let mut b = BoundingBox {
        x1: f64::INFINITY,
        y1: f64::INFINITY,
        x2: f64::NEG_INFINITY,
        y2: f64::NEG_INFINITY,
    };
    for (u, v) in pixels {
        b.x1 = b.x1.min(u as f64);
        b.y1 = b.y1.min(v as f64);
        b.x2 = b.x2.max(u as f64 + stride);
        b.y2 = b.y2.max(v as f64 + stride);
    }
    if !b.x1.is_finite() {
        return BoundingBox {
            x1: 0.0,
            y1: 0.0,
            x2: 0.0,
            y2: 0.0,
        };
    }
    b
}

//! Synthetic RGB-D frames with known geometry, for tests and benchmarks: oriented boxes (door
//! leaves, handle bars, walls) seen by a pinhole camera, ray cast per pixel, with depth noise
//! that grows with range (`σ = c·z²`, as for structured-light sensors), missing pixels (NaN)
//! and flying-pixel outliers. Deterministic given the seed.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr_free::normal;

use super::cloud::{OrganizedCloud, Rgb};
use super::detection::BoundingBox;

/// A pinhole camera (optical frame: x right, y down, z forward).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PinholeCamera {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Focal length in x (pixels).
    pub fx: f64,
    /// Focal length in y (pixels).
    pub fy: f64,
    /// Principal point x.
    pub cx: f64,
    /// Principal point y.
    pub cy: f64,
}

impl Default for PinholeCamera {
    /// A 640×480 Xtion-like camera (the HSR's head RGB-D sensor class), f = 525 px.
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            fx: 525.0,
            fy: 525.0,
            cx: 319.5,
            cy: 239.5,
        }
    }
}

impl PinholeCamera {
    /// Pixel coordinates (continuous, pixel centres at `+0.5`) of a point in the camera frame.
    pub fn project(&self, p: &Point3<f64>) -> (f64, f64) {
        (
            self.fx * p.x / p.z + self.cx + 0.5,
            self.fy * p.y / p.z + self.cy + 0.5,
        )
    }
}

/// A solid box in the camera frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneBox {
    /// Pose of the box centre in the camera frame.
    pub pose: Isometry3<f64>,
    /// Half sizes along the box's own axes.
    pub half_extents: Vector3<f64>,
    /// Colour of its surface.
    pub color: Rgb,
    /// Caller's label, reported per pixel.
    pub label: usize,
}

impl SceneBox {
    /// Ray–box intersection (slab method in the box frame): the entry distance along the ray
    /// `o + t·d`, if the ray hits the box in front of the origin.
    fn hit(&self, origin: &Point3<f64>, dir: &Vector3<f64>) -> Option<f64> {
        let inv = self.pose.inverse();
        let o = inv * origin;
        let d = inv.rotation * dir;
        let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
        for a in 0..3 {
            let h = self.half_extents[a];
            if d[a].abs() < 1e-15 {
                if o[a].abs() > h {
                    return None;
                }
                continue;
            }
            let (mut ta, mut tb) = ((-h - o[a]) / d[a], (h - o[a]) / d[a]);
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
            if t0 > t1 {
                return None;
            }
        }
        (t0 > 0.0).then_some(t0)
    }

    /// Tight pixel box of the box's projection (all 8 corners in front of the camera).
    pub fn pixel_box(&self, camera: &PinholeCamera) -> BoundingBox {
        let (mut x1, mut y1, mut x2, mut y2) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for i in 0..8 {
            let s = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
            let corner = self.pose
                * Point3::new(
                    s(1) * self.half_extents.x,
                    s(2) * self.half_extents.y,
                    s(4) * self.half_extents.z,
                );
            let (u, v) = camera.project(&corner);
            x1 = x1.min(u);
            y1 = y1.min(v);
            x2 = x2.max(u);
            y2 = y2.max(v);
        }
        BoundingBox { x1, y1, x2, y2 }.clipped(camera.width as f64, camera.height as f64)
    }
}

/// Sensor imperfections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorNoise {
    /// Depth noise coefficient `c` in `σ = c·z²` (1/m).
    pub depth_coeff: f64,
    /// Fraction of pixels returned as NaN.
    pub missing_fraction: f64,
    /// Fraction of pixels moved to a random depth along their ray (flying pixels).
    pub outlier_fraction: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for SensorNoise {
    fn default() -> Self {
        Self {
            depth_coeff: 0.0015,
            missing_fraction: 0.02,
            outlier_fraction: 0.01,
            seed: 1,
        }
    }
}

/// A rendered frame: the cloud and, per pixel, the label of the box it saw (before noise).
#[derive(Debug, Clone)]
pub struct RenderedFrame {
    /// The noisy cloud.
    pub cloud: OrganizedCloud,
    /// Label of the box hit by each pixel's ray, `None` for background.
    pub labels: Vec<Option<usize>>,
    /// Noise-free surface point of each pixel (NaN for background).
    pub exact: Vec<Point3<f64>>,
}

impl RenderedFrame {
    /// Centroid of the noise-free points labelled `label` (the visible surface).
    pub fn visible_centroid(&self, label: usize) -> Option<Point3<f64>> {
        let (mut sum, mut n) = (Vector3::zeros(), 0usize);
        for (p, l) in self.exact.iter().zip(&self.labels) {
            if *l == Some(label) {
                sum += p.coords;
                n += 1;
            }
        }
        (n > 0).then(|| Point3::from(sum / n as f64))
    }
}

/// Ray casts `boxes` from `camera`; `sensor_pose` is stored in the cloud (camera in `odom`).
pub fn render(
    camera: &PinholeCamera,
    boxes: &[SceneBox],
    noise: &SensorNoise,
    sensor_pose: Isometry3<f64>,
) -> RenderedFrame {
    let mut rng = ChaCha8Rng::seed_from_u64(noise.seed);
    let n = camera.width * camera.height;
    let nan = Point3::new(f64::NAN, f64::NAN, f64::NAN);
    let mut points = vec![nan; n];
    let mut exact = vec![nan; n];
    let mut colors = vec![[0u8; 3]; n];
    let mut labels = vec![None; n];
    let origin = Point3::origin();
    for v in 0..camera.height {
        for u in 0..camera.width {
            let i = v * camera.width + u;
            let dir = Vector3::new(
                (u as f64 - camera.cx) / camera.fx,
                (v as f64 - camera.cy) / camera.fy,
                1.0,
            );
            let hit = boxes
                .iter()
                .filter_map(|b| b.hit(&origin, &dir).map(|t| (t, b)))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let Some((t, b)) = hit else { continue };
            let p = Point3::from(dir * t);
            exact[i] = p;
            labels[i] = Some(b.label);
            colors[i] = b.color;
            let draw: f64 = rng.random();
            if draw < noise.missing_fraction {
                continue;
            }
            let z = if draw < noise.missing_fraction + noise.outlier_fraction {
                p.z * rng.random_range(0.5..1.5)
            } else {
                p.z + noise.depth_coeff * p.z * p.z * normal(&mut rng)
            };
            points[i] = Point3::from(dir * z);
        }
    }
    let cloud = OrganizedCloud::from_points(
        camera.width,
        camera.height,
        &points,
        Some(colors),
        sensor_pose,
    )
    .expect("buffers are sized width × height");
    RenderedFrame {
        cloud,
        labels,
        exact,
    }
}

/// The pose in `odom` of an optical-frame camera at `height` metres above the floor, looking
/// horizontally along odom `+x` (camera z = odom x, camera x = odom −y, camera y = odom −z).
pub fn level_camera_pose(height: f64) -> Isometry3<f64> {
    let r = nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
        0.0, 0.0, 1.0, //
        -1.0, 0.0, 0.0, //
        0.0, -1.0, 0.0,
    ));
    Isometry3::from_parts(
        Translation3::new(0.0, 0.0, height),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// Standard normal samples without an extra dependency (Box–Muller).
mod rand_distr_free {
    use rand::Rng;

    /// One draw from N(0, 1).
    pub fn normal(rng: &mut impl Rng) -> f64 {
        let u1: f64 = rng.random_range(f64::EPSILON..1.0);
        let u2: f64 = rng.random();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// A handle bar on a door, in the door's plane coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandleSpec {
    /// Offset of the bar centre from the door centre: right, up (metres).
    pub offset: (f64, f64),
    /// Whether the bar runs horizontally.
    pub horizontal: bool,
    /// Bar length (metres).
    pub length: f64,
    /// Bar cross-section side (metres).
    pub thickness: f64,
    /// Gap between the door face and the back of the bar (metres).
    pub standoff: f64,
}

impl HandleSpec {
    /// A 12 cm bar, 2 cm thick, 4 cm off the door face.
    pub fn bar(offset: (f64, f64), horizontal: bool) -> Self {
        Self {
            offset,
            horizontal,
            length: 0.12,
            thickness: 0.02,
            standoff: 0.04,
        }
    }
}

/// A door leaf facing the camera.
#[derive(Debug, Clone, PartialEq)]
pub struct DoorSpec {
    /// Centre of the front face in the camera frame.
    pub center: Point3<f64>,
    /// Rotation about the vertical (camera −y) axis; 0 faces the camera squarely.
    pub yaw: f64,
    /// Width, height and thickness (metres).
    pub size: Vector3<f64>,
    /// Its handles.
    pub handles: Vec<HandleSpec>,
}

/// Ground truth of a built scene.
#[derive(Debug, Clone)]
pub struct DoorScene {
    /// Boxes to render; each box's label is its index here.
    pub boxes: Vec<SceneBox>,
    /// `(box label, unit normal pointing away from the camera)` per door.
    pub doors: Vec<(usize, Vector3<f64>)>,
    /// `(box label, horizontal?, door index)` per handle.
    pub handles: Vec<(usize, bool, usize)>,
}

/// Builds boxes for doors and their handles.
pub fn door_scene(doors: &[DoorSpec]) -> DoorScene {
    let mut scene = DoorScene {
        boxes: Vec::new(),
        doors: Vec::new(),
        handles: Vec::new(),
    };
    for (di, d) in doors.iter().enumerate() {
        let rot = UnitQuaternion::from_axis_angle(&-Vector3::y_axis(), d.yaw);
        let face = Isometry3::from_parts(Translation3::from(d.center.coords), rot);
        let label = scene.boxes.len();
        scene.boxes.push(SceneBox {
            pose: face * Isometry3::translation(0.0, 0.0, d.size.z / 2.0),
            half_extents: d.size / 2.0,
            color: [200, 170, 120],
            label,
        });
        scene.doors.push((label, rot * Vector3::z()));
        for h in &d.handles {
            let (along, across) = (h.length / 2.0, h.thickness / 2.0);
            let half = if h.horizontal {
                Vector3::new(along, across, across)
            } else {
                Vector3::new(across, along, across)
            };
            let label = scene.boxes.len();
            scene.boxes.push(SceneBox {
                pose: face
                    * Isometry3::translation(h.offset.0, -h.offset.1, -(h.standoff + across)),
                half_extents: half,
                color: [60, 60, 60],
                label,
            });
            scene.handles.push((label, h.horizontal, di));
        }
    }
    scene
}

impl DoorScene {
    /// The same scene turned by `rotation` about the camera's optical centre. Seen from a
    /// camera whose pose is `P · rotation⁻¹`, it is the original scene seen from pose `P`:
    /// e.g. a camera pitched down by θ about its x axis sees `rotated(R_x(θ))`.
    pub fn rotated(&self, rotation: UnitQuaternion<f64>) -> DoorScene {
        let turn = Isometry3::from_parts(Translation3::identity(), rotation);
        DoorScene {
            boxes: self
                .boxes
                .iter()
                .map(|b| SceneBox {
                    pose: turn * b.pose,
                    ..*b
                })
                .collect(),
            doors: self.doors.iter().map(|(l, n)| (*l, rotation * n)).collect(),
            handles: self.handles.clone(),
        }
    }
}

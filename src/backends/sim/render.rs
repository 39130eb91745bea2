//! Ray casting of a [`Scene`] into an organized cloud and an RGB image.
//!
//! Pixel `(u, v)` casts the ray `o + t·R·((u − cx)/fx, (v − cy)/fy, 1)` from the optical
//! centre `o`; with the ray's optical z fixed at 1 the time of impact *is* the depth. Each
//! primitive is culled by its projected screen rectangle and its world AABB before parry3d's
//! exact local ray cast. Colours are the surface colour shaded by the incidence cosine.
//!
//! Axis-aligned cuboids (walls, floor, most furniture) fill their AABB, so the slab test is
//! their exact cast and parry3d is called only for the other shapes.
//!
//! Depth noise: `z' = z + σ₁·z²·N(0, 1)`; a fraction of returns become outliers at a
//! uniform depth in front of the surface; returns more oblique than the grazing limit and
//! outside `[min_range, max_range]` are dropped (NaN), while the RGB pixel still shows them.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::Shape as _;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::scene::{Label, Scene, Shape};
use crate::geometry::glam_convert::{to_parry_pose, to_parry_vector};
use crate::robot::interface::{CameraIntrinsics, OrganizedCloud};

/// The depth camera's imperfections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthNoise {
    /// σ of the depth noise at 1 m (m); σ(z) = σ₁ z².
    pub sigma_at_1m: f64,
    pub outlier_rate: f64,
    /// Cosine of the grazing limit: returns with `|n · d̂|` below it are dropped.
    pub min_incidence_cos: f64,
    pub min_range: f64,
    pub max_range: f64,
}

impl DepthNoise {
    /// A perfect sensor with the given range (ground-truth renders).
    pub fn none(min_range: f64, max_range: f64) -> Self {
        DepthNoise {
            sigma_at_1m: 0.0,
            outlier_rate: 0.0,
            min_incidence_cos: 0.0,
            min_range,
            max_range,
        }
    }
}

/// A rendered frame with the per-pixel ground-truth labels.
#[derive(Debug, Clone)]
pub struct Rendered {
    pub cloud: OrganizedCloud,
    pub labels: Vec<Label>,
}

/// Per-primitive data precomputed once per frame.
struct Prepared {
    /// Index of the primitive in the scene.
    index: usize,
    shape: Shape,
    world_to_local: Pose,
    local_to_world: Pose,
    mins: [f64; 3],
    maxs: [f64; 3],
    /// Pixel rectangle `[u0, u1] × [v0, v1]` the primitive may cover.
    rect: [u32; 4],
    /// A cuboid that fills its AABB: the slab test is its exact ray cast.
    exact_aabb: bool,
}

/// Entry of a ray into an AABB (slab test): the entry distance and the axis whose slab it
/// enters last (the face hit), `None` if it misses before `t_max`.
#[inline]
fn slab_entry(
    o: &[f64; 3],
    inv_d: &[f64; 3],
    mins: &[f64; 3],
    maxs: &[f64; 3],
    t_max: f64,
) -> Option<(f64, usize)> {
    let mut t0 = 0.0f64;
    let mut t1 = t_max;
    let mut axis = 0;
    for k in 0..3 {
        let a = (mins[k] - o[k]) * inv_d[k];
        let b = (maxs[k] - o[k]) * inv_d[k];
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        if lo > t0 {
            t0 = lo;
            axis = k;
        }
        t1 = t1.min(hi);
        if t0 > t1 {
            return None;
        }
    }
    Some((t0, axis))
}

/// Whether a pose only permutes and flips the axes, so a cuboid fills its AABB exactly and
/// the slab test is its exact ray cast.
fn is_axis_aligned(pose: &Isometry3<f64>) -> bool {
    let m = pose.rotation.to_rotation_matrix();
    m.matrix()
        .iter()
        .all(|v| v.abs() < 1e-12 || (v.abs() - 1.0).abs() < 1e-12)
}

/// `N(0, 1)` quantiles at `(i + ½)/NORMAL_TABLE_SIZE`: a random index gives a normal draw
/// (discretised to 4096 levels) for the price of one integer.
const NORMAL_TABLE_SIZE: usize = 4096;

fn normal_table() -> &'static [f64; NORMAL_TABLE_SIZE] {
    static TABLE: std::sync::OnceLock<[f64; NORMAL_TABLE_SIZE]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [0.0; NORMAL_TABLE_SIZE];
        for (i, v) in t.iter_mut().enumerate() {
            *v = inverse_normal_cdf((i as f64 + 0.5) / NORMAL_TABLE_SIZE as f64);
        }
        t
    })
}

/// The standard normal quantile function (Acklam's rational approximation, |ε| < 1.2e-9).
fn inverse_normal_cdf(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.38357751867269e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// The pixel rectangle an AABB can cover; the whole image when a corner is behind the camera.
fn screen_rect(
    mins: &[f64; 3],
    maxs: &[f64; 3],
    world_to_camera: &Isometry3<f64>,
    k: &CameraIntrinsics,
) -> Option<[u32; 4]> {
    let (mut u0, mut u1, mut v0, mut v1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    let mut behind = 0;
    for i in 0..8 {
        let c = Point3::new(
            if i & 1 == 0 { mins[0] } else { maxs[0] },
            if i & 2 == 0 { mins[1] } else { maxs[1] },
            if i & 4 == 0 { mins[2] } else { maxs[2] },
        );
        let p = world_to_camera * c;
        if p.z <= 1e-3 {
            behind += 1;
            continue;
        }
        let u = k.fx * p.x / p.z + k.cx;
        let v = k.fy * p.y / p.z + k.cy;
        u0 = u0.min(u);
        u1 = u1.max(u);
        v0 = v0.min(v);
        v1 = v1.max(v);
    }
    let (w, h) = (k.width as f64 - 1.0, k.height as f64 - 1.0);
    if behind == 8 {
        return None;
    }
    if behind > 0 {
        return Some([0, k.width - 1, 0, k.height - 1]);
    }
    if u1 < 0.0 || v1 < 0.0 || u0 > w || v0 > h {
        return None;
    }
    Some([
        (u0.floor().max(0.0)) as u32,
        (u1.ceil().min(w)) as u32,
        (v0.floor().max(0.0)) as u32,
        (v1.ceil().min(h)) as u32,
    ])
}

fn cast(shape: &Shape, ray: &Ray, max_toi: f64) -> Option<(f64, Vector)> {
    let hit = match shape {
        Shape::Cuboid(s) => s.cast_local_ray_and_get_normal(ray, max_toi, true),
        Shape::Cylinder(s) => s.cast_local_ray_and_get_normal(ray, max_toi, true),
        Shape::Capsule(s) => s.cast_local_ray_and_get_normal(ray, max_toi, true),
        Shape::Ball(s) => s.cast_local_ray_and_get_normal(ray, max_toi, true),
    }?;
    Some((hit.time_of_impact, hit.normal))
}

/// Renders `scene` from the optical frame `camera_pose` (in `odom`). The same `seed` gives the
/// same noise; [`DepthNoise::none`] renders exact depths.
pub fn render(
    scene: &Scene,
    k: &CameraIntrinsics,
    camera_pose: &Isometry3<f64>,
    noise: &DepthNoise,
    seed: u64,
) -> Rendered {
    let world_to_camera = camera_pose.inverse();
    let prepared: Vec<Prepared> = scene
        .primitives
        .iter()
        .enumerate()
        .filter_map(|(index, p)| {
            let pose = to_parry_pose(&p.pose);
            let aabb = match &p.shape {
                Shape::Cuboid(s) => s.compute_aabb(&pose),
                Shape::Cylinder(s) => s.compute_aabb(&pose),
                Shape::Capsule(s) => s.compute_aabb(&pose),
                Shape::Ball(s) => s.compute_aabb(&pose),
            };
            let mins = [aabb.mins.x, aabb.mins.y, aabb.mins.z];
            let maxs = [aabb.maxs.x, aabb.maxs.y, aabb.maxs.z];
            let rect = screen_rect(&mins, &maxs, &world_to_camera, k)?;
            Some(Prepared {
                index,
                exact_aabb: matches!(p.shape, Shape::Cuboid(_)) && is_axis_aligned(&p.pose),
                shape: p.shape,
                world_to_local: pose.inverse(),
                local_to_world: pose,
                mins,
                maxs,
                rect,
            })
        })
        .collect();
    let n = k.pixel_count();
    let mut points = vec![[f32::NAN; 3]; n];
    let mut colours = vec![[0u8; 3]; n];
    let mut labels = vec![Label::None; n];
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let origin = camera_pose.translation.vector;
    let o = [origin.x, origin.y, origin.z];
    let parry_origin = to_parry_vector(&origin);
    let rot = camera_pose.rotation.to_rotation_matrix();
    let mut active: Vec<usize> = Vec::with_capacity(prepared.len());
    let t_max = noise.max_range * 1.5 + 1.0;
    let table = normal_table();

    for v in 0..k.height {
        active.clear();
        active.extend((0..prepared.len()).filter(|&i| {
            let r = prepared[i].rect;
            v >= r[2] && v <= r[3]
        }));
        let yc = (v as f64 - k.cy) / k.fy;
        for u in 0..k.width {
            let xc = (u as f64 - k.cx) / k.fx;
            let dc = Vector3::new(xc, yc, 1.0);
            let dw = rot * dc;
            let inv_d = [1.0 / dw.x, 1.0 / dw.y, 1.0 / dw.z];
            let ray = Ray::new(parry_origin, to_parry_vector(&dw));
            let mut best = t_max;
            // (primitive, normal, whether the normal is already in the world frame)
            let mut hit: Option<(usize, Vector, bool)> = None;
            for &i in &active {
                let p = &prepared[i];
                if u < p.rect[0] || u > p.rect[1] {
                    continue;
                }
                let Some((entry, axis)) = slab_entry(&o, &inv_d, &p.mins, &p.maxs, best) else {
                    continue;
                };
                if entry >= best {
                    continue;
                }
                if p.exact_aabb {
                    if entry <= 0.0 {
                        // The camera is inside this box: it hides nothing.
                        continue;
                    }
                    best = entry;
                    let mut normal = [0.0; 3];
                    normal[axis] = -dw[axis].signum();
                    hit = Some((i, Vector::new(normal[0], normal[1], normal[2]), true));
                    continue;
                }
                let local = ray.transform_by(&p.world_to_local);
                if let Some((toi, normal)) = cast(&p.shape, &local, best) {
                    if toi < best && toi > 0.0 {
                        best = toi;
                        hit = Some((i, normal, false));
                    }
                }
            }
            let idx = (v * k.width + u) as usize;
            let Some((i, normal, in_world)) = hit else {
                continue;
            };
            let prim = &scene.primitives[prepared[i].index];
            let normal = if in_world {
                normal
            } else {
                prepared[i].local_to_world.rotation * normal
            };
            let dnorm = dw.norm();
            let cos = ((normal.x * dw.x + normal.y * dw.y + normal.z * dw.z) / dnorm).abs();
            let shade = 0.3 + 0.7 * cos;
            colours[idx] = [
                (prim.colour[0] as f64 * shade) as u8,
                (prim.colour[1] as f64 * shade) as u8,
                (prim.colour[2] as f64 * shade) as u8,
            ];
            labels[idx] = prim.label;

            let z = best;
            // One draw per pixel: 32 bits decide an outlier, 12 bits pick the normal quantile.
            let bits: u64 = rng.random();
            let outlier_draw = (bits as u32) as f64 / 4_294_967_296.0;
            let gauss = table[((bits >> 32) as usize) & (NORMAL_TABLE_SIZE - 1)];
            let mut depth = z + noise.sigma_at_1m * z * z * gauss;
            if outlier_draw < noise.outlier_rate {
                // Spread over the ray in front of the surface, from the same draw.
                let s = outlier_draw / noise.outlier_rate;
                depth = noise.min_range + s * (z - noise.min_range).max(0.0);
            }
            if cos < noise.min_incidence_cos || depth < noise.min_range || depth > noise.max_range {
                continue;
            }
            points[idx] = [(xc * depth) as f32, (yc * depth) as f32, depth as f32];
        }
    }
    Rendered {
        cloud: OrganizedCloud::new(
            k.width as usize,
            k.height as usize,
            points,
            Some(colours),
            *camera_pose,
        )
        .and_then(|c| c.with_intrinsics(*k))
        .expect("buffers are sized by the intrinsics"),
        labels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backends::sim::scene::{Label, Primitive};
    use nalgebra::{Translation3, UnitQuaternion};
    use parry3d_f64::shape::Cuboid;

    fn small_camera() -> CameraIntrinsics {
        CameraIntrinsics {
            width: 64,
            height: 48,
            fx: 53.74,
            fy: 53.74,
            cx: 31.5,
            cy: 23.5,
        }
    }

    /// A large wall 1.5 m ahead along the optical axis, turned by `deg` about the image's
    /// vertical axis.
    fn wall_scene(deg: f64) -> Scene {
        Scene {
            primitives: vec![Primitive {
                shape: Shape::Cuboid(Cuboid::new(Vector::new(5.0, 5.0, 0.01))),
                pose: Isometry3::from_parts(
                    Translation3::new(0.0, 0.0, 1.5),
                    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), deg.to_radians()),
                ),
                colour: [200, 100, 50],
                label: Label::Wall,
            }],
        }
    }

    fn noise() -> DepthNoise {
        DepthNoise {
            sigma_at_1m: 0.0,
            outlier_rate: 0.0,
            min_incidence_cos: 80f64.to_radians().cos(),
            min_range: 0.3,
            max_range: 6.0,
        }
    }

    #[test]
    fn exact_depths_lie_on_the_surface() {
        let r = render(
            &wall_scene(0.0),
            &small_camera(),
            &Isometry3::identity(),
            &noise(),
            1,
        );
        assert_eq!(r.cloud.finite_count(), 64 * 48);
        for p in r.cloud.points() {
            assert!((p[2] - 1.49).abs() < 1e-5, "front face at 1.49 m: {p:?}");
        }
        assert!(r.labels.iter().all(|l| *l == Label::Wall));
    }

    #[test]
    fn grazing_surfaces_drop_out_but_stay_visible_in_rgb() {
        let r = render(
            &wall_scene(86.0),
            &small_camera(),
            &Isometry3::identity(),
            &noise(),
            1,
        );
        let hits = r.labels.iter().filter(|l| **l == Label::Wall).count();
        assert!(hits > 0);
        // Only pixels whose rays meet the surface within 80° of its normal keep their depth.
        assert!(
            r.cloud.finite_count() < hits / 2,
            "{} of {hits}",
            r.cloud.finite_count()
        );
        let seen: usize = r
            .cloud
            .colours()
            .unwrap()
            .iter()
            .filter(|c| c[0] > 0)
            .count();
        assert_eq!(seen, hits);
        let r = render(
            &wall_scene(40.0),
            &small_camera(),
            &Isometry3::identity(),
            &noise(),
            1,
        );
        let hits = r.labels.iter().filter(|l| **l == Label::Wall).count();
        assert_eq!(
            r.cloud.finite_count(),
            hits,
            "at most 40° + 31° incidence every return stays"
        );
    }

    #[test]
    fn the_normal_table_is_standard_normal() {
        assert!((inverse_normal_cdf(0.975) - 1.959964).abs() < 1e-5);
        assert!((inverse_normal_cdf(0.001) + 3.090232).abs() < 1e-5);
        assert!(inverse_normal_cdf(0.5).abs() < 1e-12);
        let t = normal_table();
        let n = t.len() as f64;
        let mean = t.iter().sum::<f64>() / n;
        let var = t.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
        assert!(
            mean.abs() < 1e-9 && (var - 1.0).abs() < 0.01,
            "mean {mean}, var {var}"
        );
    }

    #[test]
    fn out_of_range_returns_are_missing() {
        let mut n = noise();
        n.max_range = 1.0;
        let r = render(
            &wall_scene(0.0),
            &small_camera(),
            &Isometry3::identity(),
            &n,
            1,
        );
        assert_eq!(r.cloud.finite_count(), 0);
    }

    #[test]
    fn same_seed_same_noise() {
        let n = DepthNoise {
            sigma_at_1m: 0.0015,
            outlier_rate: 0.01,
            ..noise()
        };
        let a = render(
            &wall_scene(20.0),
            &small_camera(),
            &Isometry3::identity(),
            &n,
            9,
        );
        let b = render(
            &wall_scene(20.0),
            &small_camera(),
            &Isometry3::identity(),
            &n,
            9,
        );
        let c = render(
            &wall_scene(20.0),
            &small_camera(),
            &Isometry3::identity(),
            &n,
            10,
        );
        let bits = |r: &Rendered| {
            r.cloud
                .points()
                .iter()
                .flatten()
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&a), bits(&b));
        assert_ne!(bits(&a), bits(&c));
    }
}

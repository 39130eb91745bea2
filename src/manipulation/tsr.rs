//! Task Space Regions (Berenson et al.; thesis 5.3.2): a region of end-effector poses
//! `T0_e = T0_w · Tw(d) · Tw_e` for displacements `d` inside the bounds `Bw`.
//!
//! - `T0_w`: the region's frame `w` in the world (planning) frame `0`.
//! - `Tw_e`: the end-effector offset, the pose of the end effector `e` in `w` when `d = 0`.
//! - `Bw`: 6 × 2 bounds `[min, max]` on `d = [x, y, z, roll, pitch, yaw]` in `w`, rotations
//!   in the roll-pitch-yaw convention `R = Rz(yaw) Ry(pitch) Rx(roll)`.
//!
//! The displacement and distance follow thesis 5.3.2.2 exactly: for an end-effector pose
//! `T0_s`, `T0_s' = T0_s (Tw_e)⁻¹`, `Tw_s' = (T0_w)⁻¹ T0_s'`,
//! `dʷ = [t; atan2(R32, R33); −asin(R31); atan2(R21, R11)]`, and each component of
//! `Δx` is `dʷᵢ − Bᵢ,₁` below the bounds, `dʷᵢ − Bᵢ,₂` above, 0 inside; the distance is `‖Δx‖`.

use nalgebra::{Isometry3, Translation3, Vector6};
use rand::Rng;

use super::error::ManipulationError;
use crate::geometry::rotation_from_rpy;

/// Names of the six displacement coordinates, for messages.
pub const COORDINATES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

/// The 6 × 2 bounds `Bw`: row `i` is `[min, max]` of coordinate `i` (x, y, z in m; roll,
/// pitch, yaw in rad).
pub type Bounds = [[f64; 2]; 6];

/// A Task Space Region.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tsr {
    t0_w: Isometry3<f64>,
    tw_e: Isometry3<f64>,
    bw: Bounds,
}

impl Tsr {
    /// A region, checked: everything finite, `min ≤ max` in every row, roll and yaw bounds in
    /// `[−π, π]` and pitch bounds in `[−π/2, π/2]` (the ranges the RPY extraction returns,
    /// so a sampled pose always measures inside its region).
    pub fn new(
        t0_w: Isometry3<f64>,
        tw_e: Isometry3<f64>,
        bw: Bounds,
    ) -> Result<Self, ManipulationError> {
        check_pose("T0_w", &t0_w)?;
        check_pose("Tw_e", &tw_e)?;
        check_bounds(&bw)?;
        Ok(Self { t0_w, tw_e, bw })
    }

    /// The region frame `w` in the world.
    pub fn t0_w(&self) -> &Isometry3<f64> {
        &self.t0_w
    }

    /// The end-effector offset in `w`.
    pub fn tw_e(&self) -> &Isometry3<f64> {
        &self.tw_e
    }

    /// The bounds `Bw`.
    pub fn bounds(&self) -> &Bounds {
        &self.bw
    }

    /// The same region with `T0_w` replaced (TSR chains move a region's frame).
    pub fn with_frame(&self, t0_w: Isometry3<f64>) -> Self {
        Self { t0_w, ..*self }
    }

    /// `dʷ`: the unclipped displacement of end-effector pose `t0_s` in `w` coordinates.
    pub fn pose_displacement(&self, t0_s: &Isometry3<f64>) -> Vector6<f64> {
        let tw_s = self.t0_w.inverse() * t0_s * self.tw_e.inverse();
        displacement_from_transform(&tw_s)
    }

    /// `Δx`: the displacement of `t0_s` clipped to the bounds (zero inside the region).
    pub fn displacement(&self, t0_s: &Isometry3<f64>) -> Vector6<f64> {
        clip_to_bounds(&self.pose_displacement(t0_s), &self.bw)
    }

    /// `‖Δx‖`, the distance of `t0_s` to the region.
    pub fn distance(&self, t0_s: &Isometry3<f64>) -> f64 {
        self.displacement(t0_s).norm()
    }

    /// True when `t0_s` lies in the region to within `tolerance` (distance).
    pub fn contains(&self, t0_s: &Isometry3<f64>, tolerance: f64) -> bool {
        self.distance(t0_s) <= tolerance
    }

    /// The end-effector pose at displacement `d`: `T0_w · Tw(d) · Tw_e`.
    pub fn pose_at(&self, d: &Vector6<f64>) -> Isometry3<f64> {
        self.t0_w * transform_from_displacement(d) * self.tw_e
    }

    /// The pose of `t0_s` moved onto the closest point of the region in displacement
    /// coordinates: `T0_w · Tw(clamp(dʷ)) · Tw_e`. Projection drives the end effector here.
    pub fn nearest_pose(&self, t0_s: &Isometry3<f64>) -> Isometry3<f64> {
        let d = self.pose_displacement(t0_s);
        let clamped = d - clip_to_bounds(&d, &self.bw);
        self.pose_at(&clamped)
    }

    /// A displacement drawn uniformly inside the bounds.
    pub fn sample_displacement<R: Rng + ?Sized>(&self, rng: &mut R) -> Vector6<f64> {
        sample_in_bounds(&self.bw, rng)
    }

    /// An end-effector pose drawn from the region (uniform in the displacement box).
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Isometry3<f64> {
        let d = self.sample_displacement(rng);
        self.pose_at(&d)
    }
}

/// `[t; atan2(R32, R33); −asin(R31); atan2(R21, R11)]` of a transform (thesis 5.3.2.2).
pub fn displacement_from_transform(t: &Isometry3<f64>) -> Vector6<f64> {
    let r = t.rotation.to_rotation_matrix();
    let m = r.matrix();
    let p = t.translation.vector;
    Vector6::new(
        p.x,
        p.y,
        p.z,
        m[(2, 1)].atan2(m[(2, 2)]),
        -m[(2, 0)].clamp(-1.0, 1.0).asin(),
        m[(1, 0)].atan2(m[(0, 0)]),
    )
}

/// `Tw(d)`: translation `d[0..3]`, rotation `Rz(d5) Ry(d4) Rx(d3)`.
pub fn transform_from_displacement(d: &Vector6<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(d[0], d[1], d[2]),
        rotation_from_rpy(d[3], d[4], d[5]),
    )
}

/// Per coordinate: `d − min` below, `d − max` above, 0 inside.
pub fn clip_to_bounds(d: &Vector6<f64>, bw: &Bounds) -> Vector6<f64> {
    let mut dx = Vector6::zeros();
    for i in 0..6 {
        let [lo, hi] = bw[i];
        dx[i] = if d[i] < lo {
            d[i] - lo
        } else if d[i] > hi {
            d[i] - hi
        } else {
            0.0
        };
    }
    dx
}

/// A displacement uniform in the bounds (degenerate rows give their single value).
pub fn sample_in_bounds<R: Rng + ?Sized>(bw: &Bounds, rng: &mut R) -> Vector6<f64> {
    let mut d = Vector6::zeros();
    for i in 0..6 {
        let [lo, hi] = bw[i];
        d[i] = if hi > lo {
            rng.random_range(lo..=hi)
        } else {
            lo
        };
    }
    d
}

fn check_pose(name: &str, t: &Isometry3<f64>) -> Result<(), ManipulationError> {
    let finite = t.translation.vector.iter().all(|v| v.is_finite())
        && t.rotation.coords.iter().all(|v| v.is_finite());
    if finite {
        Ok(())
    } else {
        Err(ManipulationError::NonFinite(format!(
            "{name} is not finite"
        )))
    }
}

/// Checks a 6 × 2 bounds matrix (see [`Tsr::new`]).
pub fn check_bounds(bw: &Bounds) -> Result<(), ManipulationError> {
    use std::f64::consts::{FRAC_PI_2, PI};
    const SLACK: f64 = 1e-12;
    for (i, [lo, hi]) in bw.iter().enumerate() {
        let name = COORDINATES[i];
        if !lo.is_finite() || !hi.is_finite() {
            return Err(ManipulationError::NonFinite(format!(
                "bound on {name} is not finite"
            )));
        }
        if lo > hi {
            return Err(ManipulationError::BadBounds(format!(
                "{name}: min {lo} > max {hi}"
            )));
        }
        let limit = match i {
            3 | 5 => PI,
            4 => FRAC_PI_2,
            _ => f64::INFINITY,
        };
        if lo.abs() > limit + SLACK || hi.abs() > limit + SLACK {
            return Err(ManipulationError::BadBounds(format!(
                "{name}: bounds [{lo}, {hi}] leave [-{limit}, {limit}]"
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::UnitQuaternion;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn region() -> Tsr {
        let t0_w = Isometry3::from_parts(
            Translation3::new(1.0, 0.5, 0.8),
            UnitQuaternion::from_euler_angles(0.0, 0.0, 0.7),
        );
        let tw_e = Isometry3::from_parts(
            Translation3::new(0.0, 0.1, 0.05),
            UnitQuaternion::from_euler_angles(0.0, 0.3, 0.0),
        );
        let bw = [
            [-0.1, 0.1],
            [0.0, 0.0],
            [-0.3, 0.0],
            [0.0, 0.0],
            [0.0, 0.0],
            [-0.5, 0.5],
        ];
        Tsr::new(t0_w, tw_e, bw).unwrap()
    }

    #[test]
    fn displacement_round_trips_inside_the_rpy_ranges() {
        let d = Vector6::new(0.1, -0.2, 0.3, 0.4, -0.5, 2.5);
        let back = displacement_from_transform(&transform_from_displacement(&d));
        assert!((back - d).norm() < 1e-12, "{back:?}");
    }

    #[test]
    fn distance_is_zero_inside_and_hand_computed_outside() {
        let tsr = region();
        let inside = tsr.pose_at(&Vector6::new(0.05, 0.0, -0.2, 0.0, 0.0, 0.3));
        assert!(tsr.distance(&inside) < 1e-12);
        // x over by 0.05, z under by 0.1, yaw over by 0.2, y off by 0.03: Δx by hand.
        let outside = tsr.pose_at(&Vector6::new(0.15, 0.03, -0.4, 0.0, 0.0, 0.7));
        let dx = tsr.displacement(&outside);
        let expected = Vector6::new(0.05, 0.03, -0.1, 0.0, 0.0, 0.2);
        assert!((dx - expected).norm() < 1e-12, "{dx:?}");
        let hand = (0.05f64.powi(2) + 0.03f64.powi(2) + 0.1f64.powi(2) + 0.2f64.powi(2)).sqrt();
        assert!((tsr.distance(&outside) - hand).abs() < 1e-12);
    }

    #[test]
    fn distance_follows_the_thesis_formula_for_an_arbitrary_pose() {
        let tsr = region();
        let pose = Isometry3::from_parts(
            Translation3::new(1.3, 0.2, 0.5),
            UnitQuaternion::from_euler_angles(0.2, -0.1, 1.1),
        );
        // T_s'^w = (T_w^o)^-1 T_s^o (T_e^w)^-1, then RPY from the matrix entries.
        let tws = tsr.t0_w().inverse() * pose * tsr.tw_e().inverse();
        let m = tws.rotation.to_rotation_matrix().into_inner();
        let t = tws.translation.vector;
        let d = [
            t.x,
            t.y,
            t.z,
            m[(2, 1)].atan2(m[(2, 2)]),
            -m[(2, 0)].asin(),
            m[(1, 0)].atan2(m[(0, 0)]),
        ];
        let mut sq = 0.0;
        for (i, v) in d.iter().enumerate() {
            let [lo, hi] = tsr.bounds()[i];
            let c = if *v < lo {
                v - lo
            } else if *v > hi {
                v - hi
            } else {
                0.0
            };
            sq += c * c;
        }
        assert!((tsr.distance(&pose) - sq.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn sampled_poses_lie_in_the_region() {
        let tsr = region();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..500 {
            let pose = tsr.sample(&mut rng);
            assert!(tsr.distance(&pose) < 1e-9);
            let d = tsr.pose_displacement(&pose);
            for i in 0..6 {
                assert!(d[i] >= tsr.bounds()[i][0] - 1e-9 && d[i] <= tsr.bounds()[i][1] + 1e-9);
            }
        }
    }

    #[test]
    fn nearest_pose_is_in_the_region() {
        let tsr = region();
        let pose = Isometry3::translation(2.0, 0.0, 0.0);
        let near = tsr.nearest_pose(&pose);
        assert!(tsr.distance(&near) < 1e-9);
        assert!(tsr.distance(&pose) > 0.1);
    }

    #[test]
    fn bad_bounds_and_poses_are_typed_errors() {
        let id = Isometry3::identity();
        let mut bw = [[0.0, 0.0]; 6];
        bw[0] = [0.1, -0.1];
        assert!(matches!(
            Tsr::new(id, id, bw),
            Err(ManipulationError::BadBounds(_))
        ));
        bw[0] = [0.0, f64::NAN];
        assert!(matches!(
            Tsr::new(id, id, bw),
            Err(ManipulationError::NonFinite(_))
        ));
        bw[0] = [0.0, 0.0];
        bw[4] = [-2.0, 0.0];
        assert!(matches!(
            Tsr::new(id, id, bw),
            Err(ManipulationError::BadBounds(_))
        ));
        let nan = Isometry3::translation(f64::NAN, 0.0, 0.0);
        assert!(matches!(
            Tsr::new(nan, id, [[0.0, 0.0]; 6]),
            Err(ManipulationError::NonFinite(_))
        ));
    }
}

//! TSR chains (Berenson et al.): regions composed in series, the frame of region `i + 1` being
//! the end-effector frame of region `i`, so the end effector is at
//! `T0_e = T0_w¹ · Tw(d¹) · Tw_e¹ · Tw(d²) · Tw_e² · …`. The `T0_w` of every region after the
//! first is ignored. Chains express motions with several freedoms in series, e.g. a door
//! swinging about its hinge while the lever handle turns.
//!
//! The distance of a pose to a chain is the distance to the last region, minimised over the
//! displacements of the others inside their bounds:
//! `min_{d¹…dⁿ⁻¹ ∈ B} ‖Δxⁿ(T0_s; d¹…dⁿ⁻¹)‖`, found by damped Gauss–Newton with a
//! finite-difference Jacobian and clamping to the bounds (Berenson's "virtual manipulator").

use nalgebra::{DMatrix, DVector, Isometry3, Vector6};
use rand::Rng;

use super::error::ManipulationError;
use super::tsr::{sample_in_bounds, transform_from_displacement, Tsr};

/// Settings of the chain distance minimisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainDistanceOptions {
    /// Gauss–Newton iterations (default 100).
    pub max_iterations: usize,
    /// Stop when the distance is below this (default 1e-9).
    pub tolerance: f64,
    /// Finite-difference step (default 1e-7).
    pub step: f64,
}

impl Default for ChainDistanceOptions {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            tolerance: 1e-9,
            step: 1e-7,
        }
    }
}

/// A chain of Task Space Regions.
#[derive(Debug, Clone, PartialEq)]
pub struct TsrChain {
    regions: Vec<Tsr>,
}

/// The distance to a chain and the displacements of the leading regions that achieve it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainDistance {
    pub distance: f64,
    /// Displacement of each region but the last.
    pub leading: Vec<Vector6<f64>>,
}

impl TsrChain {
    /// A chain of at least one region.
    pub fn new(regions: Vec<Tsr>) -> Result<Self, ManipulationError> {
        if regions.is_empty() {
            return Err(ManipulationError::Empty(
                "a TSR chain needs a region".into(),
            ));
        }
        Ok(Self { regions })
    }

    pub fn regions(&self) -> &[Tsr] {
        &self.regions
    }

    /// The end-effector pose with one displacement per region.
    pub fn pose_at(
        &self,
        displacements: &[Vector6<f64>],
    ) -> Result<Isometry3<f64>, ManipulationError> {
        if displacements.len() != self.regions.len() {
            return Err(ManipulationError::BadParameter(format!(
                "{} displacements for {} regions",
                displacements.len(),
                self.regions.len()
            )));
        }
        let mut pose = *self.regions[0].t0_w();
        for (tsr, d) in self.regions.iter().zip(displacements) {
            pose = pose * transform_from_displacement(d) * tsr.tw_e();
        }
        Ok(pose)
    }

    /// A pose drawn from the chain: every region's displacement uniform in its bounds.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> Isometry3<f64> {
        let mut pose = *self.regions[0].t0_w();
        for tsr in &self.regions {
            pose = pose
                * transform_from_displacement(&sample_in_bounds(tsr.bounds(), rng))
                * tsr.tw_e();
        }
        pose
    }

    /// The last region with its frame placed by the leading displacements.
    fn last_region(&self, leading: &[Vector6<f64>]) -> Tsr {
        let mut frame = *self.regions[0].t0_w();
        for (tsr, d) in self.regions.iter().zip(leading) {
            frame = frame * transform_from_displacement(d) * tsr.tw_e();
        }
        self.regions[self.regions.len() - 1].with_frame(frame)
    }

    /// The displacement of `t0_s` to the chain (last region's `Δx`) with given leading
    /// displacements.
    pub fn displacement_with(
        &self,
        t0_s: &Isometry3<f64>,
        leading: &[Vector6<f64>],
    ) -> Vector6<f64> {
        self.last_region(leading).displacement(t0_s)
    }

    /// The distance of `t0_s` to the chain (see the module docs).
    pub fn distance(&self, t0_s: &Isometry3<f64>, options: &ChainDistanceOptions) -> ChainDistance {
        let n = self.regions.len() - 1;
        let mut leading: Vec<Vector6<f64>> = self.regions[..n]
            .iter()
            .map(|t| Vector6::from_fn(|i, _| 0.5 * (t.bounds()[i][0] + t.bounds()[i][1])))
            .collect();
        let mut r = self.displacement_with(t0_s, &leading);
        if n == 0 {
            return ChainDistance {
                distance: r.norm(),
                leading,
            };
        }
        // Free parameters: the non-degenerate bound rows of the leading regions.
        let free: Vec<(usize, usize)> = (0..n)
            .flat_map(|k| (0..6).map(move |i| (k, i)))
            .filter(|&(k, i)| {
                let [lo, hi] = self.regions[k].bounds()[i];
                hi > lo
            })
            .collect();
        let m = free.len();
        if m == 0 {
            return ChainDistance {
                distance: r.norm(),
                leading,
            };
        }
        let mut jac = DMatrix::<f64>::zeros(6, m);
        let mut lambda = 1e-3;
        let mut trial = leading.clone();
        for _ in 0..options.max_iterations {
            if r.norm() < options.tolerance {
                break;
            }
            for (c, &(k, i)) in free.iter().enumerate() {
                trial.copy_from_slice(&leading);
                trial[k][i] += options.step;
                let rp = self.displacement_with(t0_s, &trial);
                jac.set_column(c, &((rp - r) / options.step));
            }
            let jt = jac.transpose();
            let rhs = -(&jt * DVector::from_column_slice(r.as_slice()));
            let mut improved = false;
            for _ in 0..8 {
                let mut h = &jt * &jac;
                for d in 0..m {
                    h[(d, d)] += lambda;
                }
                let Some(step) = h.lu().solve(&rhs) else {
                    break;
                };
                trial.copy_from_slice(&leading);
                for (c, &(k, i)) in free.iter().enumerate() {
                    let [lo, hi] = self.regions[k].bounds()[i];
                    trial[k][i] = (trial[k][i] + step[c]).clamp(lo, hi);
                }
                let rt = self.displacement_with(t0_s, &trial);
                if rt.norm() < r.norm() {
                    leading.copy_from_slice(&trial);
                    r = rt;
                    lambda = (lambda * 0.3).max(1e-12);
                    improved = true;
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
        }
        ChainDistance {
            distance: r.norm(),
            leading,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// A door hinge (roll about x in [0, 1]) carrying a lever handle turning about its own
    /// axis (yaw in [-0.6, 0]).
    fn door_with_lever() -> TsrChain {
        let hinge = Tsr::new(
            Isometry3::translation(1.0, 0.0, 0.9),
            Isometry3::translation(0.0, -0.7, 0.0),
            [
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 1.0],
                [0.0, 0.0],
                [0.0, 0.0],
            ],
        )
        .unwrap();
        let lever = Tsr::new(
            Isometry3::identity(),
            Isometry3::from_parts(
                Translation3::new(0.0, 0.08, -0.05),
                UnitQuaternion::identity(),
            ),
            [
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [-0.6, 0.0],
            ],
        )
        .unwrap();
        TsrChain::new(vec![hinge, lever]).unwrap()
    }

    #[test]
    fn sampled_chain_poses_are_at_zero_distance() {
        let chain = door_with_lever();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for _ in 0..50 {
            let pose = chain.sample(&mut rng);
            let d = chain.distance(&pose, &ChainDistanceOptions::default());
            assert!(d.distance < 1e-6, "{}", d.distance);
        }
    }

    #[test]
    fn pose_beyond_the_hinge_range_is_at_positive_distance() {
        let chain = door_with_lever();
        let beyond = chain
            .pose_at(&[Vector6::new(0.0, 0.0, 0.0, 1.4, 0.0, 0.0), Vector6::zeros()])
            .unwrap();
        let d = chain.distance(&beyond, &ChainDistanceOptions::default());
        assert!(d.distance > 0.05, "{}", d.distance);
        // The best hinge angle is at its upper bound.
        assert!((d.leading[0][3] - 1.0).abs() < 1e-3, "{:?}", d.leading[0]);
    }

    #[test]
    fn a_single_region_chain_measures_like_the_region() {
        let tsr = Tsr::new(
            Isometry3::translation(0.5, 0.0, 0.0),
            Isometry3::identity(),
            [
                [-0.1, 0.1],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
                [0.0, 0.0],
            ],
        )
        .unwrap();
        let chain = TsrChain::new(vec![tsr]).unwrap();
        let pose = Isometry3::translation(0.9, 0.1, 0.0);
        let d = chain.distance(&pose, &ChainDistanceOptions::default());
        assert!((d.distance - tsr.distance(&pose)).abs() < 1e-12);
        assert!(matches!(
            TsrChain::new(vec![]),
            Err(ManipulationError::Empty(_))
        ));
    }
}

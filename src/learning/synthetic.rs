//! Synthetic handle trajectories with known ground truth, for tests, benchmarks
//! and the experiments: a door opened in steps, observed with Gaussian noise and
//! uniform outliers.

use nalgebra::{Isometry3, Quaternion, UnitQuaternion, Vector3};
use rand::Rng;
use serde::{Deserialize, Serialize};

use super::models::ArticulationModel;
use super::orientation::rotation_at;

/// A true mechanism in the handle frame: the handle starts at the origin, first
/// moves along +x (away from the door), z is up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Mechanism {
    /// A hinged door of `radius` (hinge to handle), hinge on the left (+y) or right.
    Revolute { radius: f64, hinge_left: bool },
    /// A drawer pulled along +x.
    Prismatic,
}

impl Mechanism {
    /// The model in the handle frame, moved by `pose` into the observation frame.
    pub fn model(&self, pose: &Isometry3<f64>) -> ArticulationModel {
        let local = match *self {
            Mechanism::Revolute { radius, hinge_left } => {
                let side = if hinge_left { 1.0 } else { -1.0 };
                ArticulationModel::Revolute {
                    center: Vector3::new(0.0, side * radius, 0.0),
                    axis: Vector3::new(0.0, 0.0, side),
                    radius,
                    reference: Vector3::new(0.0, -side, 0.0),
                }
            }
            Mechanism::Prismatic => ArticulationModel::Prismatic {
                origin: Vector3::zeros(),
                direction: Vector3::x(),
            },
        };
        local.transformed(pose)
    }
}

/// How a trajectory is observed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Number of observations, evenly spaced in configuration.
    pub count: usize,
    /// Gaussian noise per axis, metres.
    pub sigma: f64,
    /// Probability that an observation is an outlier.
    pub outlier_ratio: f64,
    /// Outliers are the true point plus a uniform offset in `[−extent, extent]³`.
    pub outlier_extent: f64,
}

/// A standard normal sample (Box–Muller).
pub fn standard_normal<R: Rng>(rng: &mut R) -> f64 {
    let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Observations of `model` from configuration 0 to `q_end` (radians or metres).
pub fn observe<R: Rng>(
    model: &ArticulationModel,
    q_end: f64,
    obs: &Observation,
    rng: &mut R,
) -> Vec<Vector3<f64>> {
    (0..obs.count)
        .map(|i| noisy_point(model, configuration(i, q_end, obs), obs, rng).0)
        .collect()
}

/// Observations of the handle's pose: it starts with orientation `start` and turns
/// as the model does. Orientation noise is a Gaussian rotation vector of
/// `sigma_rotation` radians per axis; an outlier also gets a uniformly random
/// orientation.
pub fn observe_poses<R: Rng>(
    model: &ArticulationModel,
    q_end: f64,
    obs: &Observation,
    start: UnitQuaternion<f64>,
    sigma_rotation: f64,
    rng: &mut R,
) -> (Vec<Vector3<f64>>, Vec<UnitQuaternion<f64>>) {
    (0..obs.count)
        .map(|i| {
            let q = configuration(i, q_end, obs);
            let (point, outlier) = noisy_point(model, q, obs, rng);
            let orientation = if outlier {
                random_rotation(rng)
            } else {
                let noise = Vector3::new(
                    standard_normal(rng),
                    standard_normal(rng),
                    standard_normal(rng),
                ) * sigma_rotation;
                UnitQuaternion::from_scaled_axis(noise) * rotation_at(model, q) * start
            };
            (point, orientation)
        })
        .unzip()
}

/// The configuration of observation `i`, evenly spaced from 0 to `q_end`.
fn configuration(i: usize, q_end: f64, obs: &Observation) -> f64 {
    q_end * i as f64 / obs.count.saturating_sub(1).max(1) as f64
}

/// The observed point at configuration `q`, and whether it is an outlier.
fn noisy_point<R: Rng>(
    model: &ArticulationModel,
    q: f64,
    obs: &Observation,
    rng: &mut R,
) -> (Vector3<f64>, bool) {
    let truth = model.point_at(q);
    if rng.random::<f64>() < obs.outlier_ratio {
        let e = obs.outlier_extent;
        let offset = Vector3::new(
            rng.random_range(-e..=e),
            rng.random_range(-e..=e),
            rng.random_range(-e..=e),
        );
        (truth + offset, true)
    } else {
        let noise = Vector3::new(
            standard_normal(rng),
            standard_normal(rng),
            standard_normal(rng),
        );
        (truth + noise * obs.sigma, false)
    }
}

/// A uniformly random rotation (a normalised 4-D Gaussian quaternion).
pub fn random_rotation<R: Rng>(rng: &mut R) -> UnitQuaternion<f64> {
    loop {
        let q = Quaternion::new(
            standard_normal(rng),
            standard_normal(rng),
            standard_normal(rng),
            standard_normal(rng),
        );
        if q.norm() > 1e-6 {
            return UnitQuaternion::from_quaternion(q);
        }
    }
}

/// A random pose: rotation uniform enough for tests (random axis and angle),
/// translation within ±1 m.
pub fn random_pose<R: Rng>(rng: &mut R) -> Isometry3<f64> {
    let axis = Vector3::new(
        standard_normal(rng),
        standard_normal(rng),
        standard_normal(rng),
    );
    let axis = if axis.norm() > 1e-9 {
        axis.normalize()
    } else {
        Vector3::z()
    };
    let angle = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
    Isometry3::new(
        Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        ),
        axis * angle,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mechanisms_start_at_the_origin_moving_along_x() {
        for m in [
            Mechanism::Revolute {
                radius: 0.7,
                hinge_left: true,
            },
            Mechanism::Revolute {
                radius: 0.7,
                hinge_left: false,
            },
            Mechanism::Prismatic,
        ] {
            let model = m.model(&Isometry3::identity());
            assert!(model.point_at(0.0).norm() < 1e-12);
            let step = model.point_at(1e-4) - model.point_at(0.0);
            assert!(step.normalize().dot(&Vector3::x()) > 0.999_999, "{m:?}");
        }
    }
}

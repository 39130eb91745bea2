//! The candidate kinematic models of a door's handle motion (thesis 6.3):
//! rigid (no motion), prismatic (a line) and revolute (a circular arc).
//!
//! Each model maps an observation `d ∈ ℝ³` to its latent configuration `q`
//! (metres along the line, radians on the arc) and to its residual, the
//! distance from `d` to the model's manifold.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::geometry::wrap_angle;

/// Which of the candidate models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    Rigid,
    Prismatic,
    Revolute,
}

impl ModelKind {
    /// Every candidate, in the order results are reported.
    pub const ALL: [ModelKind; 3] = [ModelKind::Rigid, ModelKind::Prismatic, ModelKind::Revolute];

    /// Lower-case name, as in the JSON output and the semantic map.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::Rigid => "rigid",
            ModelKind::Prismatic => "prismatic",
            ModelKind::Revolute => "revolute",
        }
    }

    /// Parses the lower-case name.
    pub fn from_name(name: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Number of free parameters `k` used in the BIC (thesis: prismatic
    /// `(a; e)` k = 6, revolute `(c; n; r)` k = 7; rigid is a position, k = 3).
    pub fn parameter_count(self) -> usize {
        match self {
            ModelKind::Rigid => 3,
            ModelKind::Prismatic => 6,
            ModelKind::Revolute => 7,
        }
    }

    /// Number of free parameters once the constraints are taken out: a point 3,
    /// a line in ℝ³ 4 (the origin may slide along the line, `|e| = 1`), a circle
    /// in ℝ³ 6 (`|n| = 1`). The revolute model then has two parameters more than
    /// the prismatic one — the tilt of its plane about the line and its curvature —
    /// which is what a circle gains over a line on straight data.
    pub fn intrinsic_parameter_count(self) -> usize {
        match self {
            ModelKind::Rigid => 3,
            ModelKind::Prismatic => 4,
            ModelKind::Revolute => 6,
        }
    }

    /// Size of the minimal sample that determines a hypothesis.
    pub fn minimal_sample(self) -> usize {
        match self {
            ModelKind::Rigid => 1,
            ModelKind::Prismatic => 2,
            ModelKind::Revolute => 3,
        }
    }

    /// Dimension of the latent configuration `q` (0 for rigid, 1 otherwise).
    pub fn dof(self) -> usize {
        match self {
            ModelKind::Rigid => 0,
            _ => 1,
        }
    }
}

/// A kinematic model with its parameters, all in the observations' frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum ArticulationModel {
    /// The handle does not move: every observation is `position` plus noise.
    Rigid { position: Vector3<f64> },
    /// `d(q) = origin + q · direction`, `|direction| = 1`, `q` in metres.
    Prismatic {
        origin: Vector3<f64>,
        direction: Vector3<f64>,
    },
    /// `d(q) = center + radius (cos q · reference + sin q · (axis × reference))`,
    /// `|axis| = |reference| = 1`, `reference ⊥ axis`, `q` in radians.
    /// `reference` only fixes where `q = 0` is; it is not a free parameter.
    Revolute {
        center: Vector3<f64>,
        axis: Vector3<f64>,
        radius: f64,
        reference: Vector3<f64>,
    },
}

impl ArticulationModel {
    /// The model's kind.
    pub fn kind(&self) -> ModelKind {
        match self {
            ArticulationModel::Rigid { .. } => ModelKind::Rigid,
            ArticulationModel::Prismatic { .. } => ModelKind::Prismatic,
            ArticulationModel::Revolute { .. } => ModelKind::Revolute,
        }
    }

    /// Latent configuration of an observation: its projection onto the model.
    /// Revolute angles are in `(-π, π]`; see [`unwrap_angle`] for sequences.
    pub fn configuration(&self, d: &Vector3<f64>) -> f64 {
        match self {
            ArticulationModel::Rigid { .. } => 0.0,
            ArticulationModel::Prismatic { origin, direction } => (d - origin).dot(direction),
            ArticulationModel::Revolute {
                center,
                axis,
                reference,
                ..
            } => {
                let v = d - center;
                let w = v - axis * v.dot(axis);
                let y = axis.cross(reference).dot(&w);
                let x = reference.dot(&w);
                y.atan2(x)
            }
        }
    }

    /// The point of the model at configuration `q`.
    pub fn point_at(&self, q: f64) -> Vector3<f64> {
        match self {
            ArticulationModel::Rigid { position } => *position,
            ArticulationModel::Prismatic { origin, direction } => origin + direction * q,
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                reference,
            } => center + (reference * q.cos() + axis.cross(reference) * q.sin()) * *radius,
        }
    }

    /// Residual `e(d, M, θ)`: Euclidean distance from `d` to the model's manifold
    /// (the point, the line, or the circle).
    ///
    /// Circle: with `v = d − c`, `h = v·n`, `ρ = |v − h n|`: `e = √(h² + (ρ − r)²)`.
    pub fn residual(&self, d: &Vector3<f64>) -> f64 {
        match self {
            ArticulationModel::Rigid { position } => (d - position).norm(),
            ArticulationModel::Prismatic { origin, direction } => {
                let v = d - origin;
                (v - direction * v.dot(direction)).norm()
            }
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                ..
            } => {
                let v = d - center;
                let h = v.dot(axis);
                let rho = (v - axis * h).norm();
                (h * h + (rho - radius) * (rho - radius)).sqrt()
            }
        }
    }

    /// Metres travelled along the model between configurations `q0` and `q1`.
    pub fn travel(&self, q0: f64, q1: f64) -> f64 {
        match self {
            ArticulationModel::Rigid { .. } => 0.0,
            ArticulationModel::Prismatic { .. } => (q1 - q0).abs(),
            ArticulationModel::Revolute { radius, .. } => (q1 - q0).abs() * radius,
        }
    }

    /// The same mechanism expressed in another frame: `T` maps this model's frame into
    /// the new one (points `p ↦ T p`, directions `v ↦ R v`). The one model transform of the
    /// crate (synthetic mechanisms, models moved into and out of a door's frame).
    pub fn transformed(&self, t: &nalgebra::Isometry3<f64>) -> Self {
        let point = |p: &Vector3<f64>| t.transform_point(&nalgebra::Point3::from(*p)).coords;
        let vector = |v: &Vector3<f64>| t.transform_vector(v);
        match self {
            ArticulationModel::Rigid { position } => ArticulationModel::Rigid {
                position: point(position),
            },
            ArticulationModel::Prismatic { origin, direction } => ArticulationModel::Prismatic {
                origin: point(origin),
                direction: vector(direction),
            },
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                reference,
            } => ArticulationModel::Revolute {
                center: point(center),
                axis: vector(axis),
                radius: *radius,
                reference: vector(reference),
            },
        }
    }

    /// True when every number in the parameters is finite.
    pub fn is_finite(&self) -> bool {
        let ok = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        match self {
            ArticulationModel::Rigid { position } => ok(position),
            ArticulationModel::Prismatic { origin, direction } => ok(origin) && ok(direction),
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                reference,
            } => ok(center) && ok(axis) && ok(reference) && radius.is_finite(),
        }
    }
}

/// The stretch of a 1-DOF model the door actually travelled: configurations
/// `centre ± half_width` (revolute angles measured like [`ArticulationModel::configuration`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TravelledRange {
    pub centre: f64,
    pub half_width: f64,
}

impl ArticulationModel {
    /// Distance from `d` to the travelled part of the model: the manifold residual
    /// inside the range, the distance to the nearer end point outside it. A circle
    /// may then not bend to reach points beyond where the door went.
    pub fn residual_in_range(&self, d: &Vector3<f64>, range: &TravelledRange) -> f64 {
        let offset = match self {
            ArticulationModel::Rigid { .. } => return self.residual(d),
            ArticulationModel::Prismatic { .. } => self.configuration(d) - range.centre,
            ArticulationModel::Revolute { .. } => wrap_angle(self.configuration(d) - range.centre),
        };
        if offset.abs() <= range.half_width {
            self.residual(d)
        } else {
            let end = self.point_at(range.centre + range.half_width.copysign(offset));
            (d - end).norm()
        }
    }
}

/// Brings angle `a` to the branch closest to `previous` (adds multiples of 2π),
/// so a sequence of revolute configurations stays continuous past ±π.
pub fn unwrap_angle(a: f64, previous: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    a + two_pi * ((previous - a) / two_pi).round()
}

/// A unit vector perpendicular to unit `n` (any one; chosen stably).
pub(crate) fn any_perpendicular(n: &Vector3<f64>) -> Vector3<f64> {
    let helper = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    (helper - n * helper.dot(n)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn revolute_point_and_configuration_are_inverse() {
        let model = ArticulationModel::Revolute {
            center: Vector3::new(0.1, -0.5, 0.9),
            axis: Vector3::z(),
            radius: 0.5,
            reference: Vector3::y(),
        };
        for q in [-2.0, -0.3, 0.0, 0.7, 1.5, 3.0] {
            let d = model.point_at(q);
            assert!((model.configuration(&d) - q).abs() < 1e-12);
            assert!(model.residual(&d) < 1e-12);
        }
        let off = model.point_at(0.4) + Vector3::new(0.0, 0.0, 0.03);
        assert!((model.residual(&off) - 0.03).abs() < 1e-12);
    }

    #[test]
    fn prismatic_residual_is_perpendicular_distance() {
        let model = ArticulationModel::Prismatic {
            origin: Vector3::zeros(),
            direction: Vector3::x(),
        };
        let d = Vector3::new(0.3, 0.04, 0.0);
        assert!((model.residual(&d) - 0.04).abs() < 1e-12);
        assert!((model.configuration(&d) - 0.3).abs() < 1e-12);
    }

    #[test]
    fn range_limits_the_residual_to_the_travelled_arc() {
        let model = ArticulationModel::Revolute {
            center: Vector3::zeros(),
            axis: Vector3::z(),
            radius: 1.0,
            reference: Vector3::x(),
        };
        let range = TravelledRange {
            centre: 0.25,
            half_width: 0.25,
        };
        let inside = model.point_at(0.4);
        assert!(model.residual_in_range(&inside, &range) < 1e-12);
        let beyond = model.point_at(1.5);
        let expected = (beyond - model.point_at(0.5)).norm();
        assert!((model.residual_in_range(&beyond, &range) - expected).abs() < 1e-12);
        let before = model.point_at(-1.0);
        let expected = (before - model.point_at(0.0)).norm();
        assert!((model.residual_in_range(&before, &range) - expected).abs() < 1e-12);
    }

    #[test]
    fn unwrap_keeps_sequences_continuous() {
        let a = unwrap_angle(-3.1, 3.1);
        assert!((a - (-3.1 + std::f64::consts::TAU)).abs() < 1e-12);
        assert_eq!(unwrap_angle(0.5, 0.4), 0.5);
    }

    #[test]
    fn kinds_round_trip_names() {
        for k in ModelKind::ALL {
            assert_eq!(ModelKind::from_name(k.name()), Some(k));
        }
        assert_eq!(ModelKind::from_name("helical"), None);
    }
}

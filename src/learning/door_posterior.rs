//! One door, one model: a Gaussian posterior over a door's hinge (or slide) geometry,
//! refined by every opening instead of replaced by the last fit.
//!
//! Each opening's fit gives a parameter estimate and its covariance `σ² (JᵀJ)⁻¹` (the
//! geometric residuals of its inliers, `J` their Jacobian); visits fuse in information
//! form, so the uncertainty shrinks with visits. The parameters are chosen so that the
//! door's geometry is separate from where it was grasped:
//! - revolute `[p₁, p₂, t₁, t₂, r, h]`: where the hinge axis crosses the plane through the
//!   frame's origin perpendicular to a reference axis (`p`), the axis' tilt from that
//!   reference (`t`, gnomonic), the radius to the grasped point and the height of the
//!   grasp along the axis. `p` and `t` are the hinge line; `r` and `h` depend on the grasp.
//! - prismatic `[t₁, t₂]`: the slide direction's tilt from the reference direction.
//!
//! `e₁` of the tangent basis follows a hint direction (the door's normal), so `p₁` is the
//! hinge's offset from the door plane and `p₂` its distance along the door.

use nalgebra::{DMatrix, DVector, Vector3};
use serde::{Deserialize, Serialize};

use super::models::{ArticulationModel, ModelKind};

/// Repeatability of a door between visits that no single fit sees, added to each visit's
/// variance: a new opening is compared with the door's posterior at the spread real
/// openings show, and many visits claim no more than `floor / √visits`.
///
/// Calibrated on the real repeated openings of `../shared/data/articulation/` (`cargo
/// bench --bench learning -- visits` prints each parameter's standard deviation between
/// openings beside the fits' own): the fits' `σ²(JᵀJ)⁻¹` claim 3 mm and a few tenths of a
/// degree, the openings of one door differ by far more, in three groups of different
/// causes. Where the hinge is (its crossing `p₁, p₂`, the grasp's height `h`): sd 4.4, 5.1
/// and 2.5 cm between the cabinet's ten openings, the door seen from another place each
/// time (in the mission: the robot's localisation between visits).
pub const VISIT_FLOOR_HINGE_M: f64 = 0.045;
/// Where the hand held the lever (the radius `r`): sd 1.2 cm between the cabinet's openings.
pub const VISIT_FLOOR_RADIUS_M: f64 = 0.012;
/// The axis' tilts, radians (3°): sd 1.7° and 2.6° for the cabinet's hinge, 2.1° and 0.6° for
/// the drawer's slide.
pub const VISIT_FLOOR_RAD: f64 = 0.052;

/// The per-parameter repeatability floor of a posterior of `kind`: metres for the
/// hinge's crossing, the radius and the grasp height, radians for tilts.
fn visit_floors(kind: ModelKind) -> Vec<f64> {
    match kind {
        ModelKind::Revolute => vec![
            VISIT_FLOOR_HINGE_M,
            VISIT_FLOOR_HINGE_M,
            VISIT_FLOOR_RAD,
            VISIT_FLOOR_RAD,
            VISIT_FLOOR_RADIUS_M,
            VISIT_FLOOR_HINGE_M,
        ],
        ModelKind::Prismatic => vec![VISIT_FLOOR_RAD; 2],
        ModelKind::Rigid => Vec::new(),
    }
}

/// `χ²` quantiles at 0.999 for 2, 3 and 4 degrees of freedom: geometry farther than this
/// (Mahalanobis) is another door.
const CHI2_999: [f64; 5] = [0.0, 10.83, 13.82, 16.27, 18.47];

/// How far apart one kind of door's geometry may lie in two handle frames (m, rad), on
/// top of the fits' own uncertainty: the handle frame is turned by a perceived door plane,
/// good to a degree or two, and doors of one kind are not built alike to the millimetre.
pub const KIND_FLOOR_M: f64 = 0.01;
pub const KIND_FLOOR_RAD: f64 = 0.035;

/// Largest standard deviation (m or rad) of a compared component for a fit to decide a merge
/// on geometry: a short arc is compatible with any hinge and says nothing.
pub const DETERMINED_SD: f64 = 0.03;

/// Which parameters describe the door itself rather than the grasp.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Geometry {
    /// The hinge line (`p₁, p₂, t₁, t₂`) or slide direction: the same door in one frame.
    Axis,
    /// The hinge's offset from the door plane and tilt (`p₁, t₁, t₂`) or slide direction:
    /// doors of one kind, each in its own handle frame (where the hinge's distance along
    /// the door is the radius, which depends on where it was grasped).
    Kind,
}

/// A Gaussian over a door's geometry in one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DoorPosterior {
    pub kind: ModelKind,
    /// The axis the tilts are measured from (unit).
    pub reference: Vector3<f64>,
    /// First tangent direction (unit, ⊥ `reference`): along the door's normal.
    pub tangent: Vector3<f64>,
    pub mean: Vec<f64>,
    /// Row-major, `mean.len()²` entries.
    pub covariance: Vec<f64>,
    /// Openings fused into it.
    pub visits: usize,
}

/// The tangent basis `(e₁, e₂)` of `reference` with `e₁` along `hint` (or any
/// perpendicular when `hint` is parallel to it).
fn basis(reference: &Vector3<f64>, hint: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let mut e1 = hint - reference * hint.dot(reference);
    if e1.norm() < 1e-6 {
        let other = if reference.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        e1 = other - reference * other.dot(reference);
    }
    let e1 = e1.normalize();
    (e1, reference.cross(&e1))
}

/// `axis` with the sign that points its largest component the positive way: a hinge's axis
/// has no sense of its own (left- and right-hinged doors turn opposite ways about one line).
fn canonical(axis: &Vector3<f64>) -> Vector3<f64> {
    let i = axis.iamax();
    if axis[i] < 0.0 {
        -axis
    } else {
        *axis
    }
}

/// Tilt of `axis` from `reference` (gnomonic, `axis` turned to the reference's side).
fn tilt(
    axis: &Vector3<f64>,
    reference: &Vector3<f64>,
    e: &(Vector3<f64>, Vector3<f64>),
) -> [f64; 2] {
    let a = if axis.dot(reference) < 0.0 {
        -axis
    } else {
        *axis
    };
    let along = a.dot(reference).max(1e-9);
    [a.dot(&e.0) / along, a.dot(&e.1) / along]
}

fn axis_of(
    t: [f64; 2],
    reference: &Vector3<f64>,
    e: &(Vector3<f64>, Vector3<f64>),
) -> Vector3<f64> {
    (reference + e.0 * t[0] + e.1 * t[1]).normalize()
}

impl DoorPosterior {
    fn basis(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.tangent, self.reference.cross(&self.tangent))
    }

    fn dim(&self) -> usize {
        self.mean.len()
    }

    fn covariance_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_row_slice(self.dim(), self.dim(), &self.covariance)
    }

    /// Standard deviation of parameter `i`.
    pub fn sd(&self, i: usize) -> f64 {
        self.covariance[i * self.dim() + i].max(0.0).sqrt()
    }

    /// Radius (m) and its standard deviation, for a revolute door.
    pub fn radius(&self) -> Option<(f64, f64)> {
        (self.kind == ModelKind::Revolute).then(|| (self.mean[4], self.sd(4)))
    }

    /// The hinge axis (unit) or slide direction of the mean.
    pub fn axis(&self) -> Vector3<f64> {
        axis_of(
            [self.mean[self.tilt_at()], self.mean[self.tilt_at() + 1]],
            &self.reference,
            &self.basis(),
        )
    }

    /// Index of `t₁` in the parameters.
    fn tilt_at(&self) -> usize {
        match self.kind {
            ModelKind::Revolute => 2,
            _ => 0,
        }
    }

    /// The posterior of one opening's fit (`model` fitted to `points`, noise `sigma`), in
    /// the points' frame; `normal` is the door's normal there. `None` for a rigid model or
    /// when the points do not determine the parameters at all.
    pub fn from_fit(
        model: &ArticulationModel,
        points: &[Vector3<f64>],
        sigma: f64,
        normal: &Vector3<f64>,
    ) -> Option<DoorPosterior> {
        if sigma.is_nan() || sigma <= 0.0 || !model.is_finite() {
            return None;
        }
        let inliers: Vec<Vector3<f64>> = points
            .iter()
            .filter(|p| p.iter().all(|v| v.is_finite()) && model.residual(p) <= 3.0 * sigma)
            .copied()
            .collect();
        match *model {
            ArticulationModel::Rigid { .. } => None,
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                ..
            } => {
                let reference = canonical(&axis);
                let e = basis(&reference, normal);
                let h = center.dot(&reference);
                let p = center - reference * h;
                let t = tilt(&axis, &reference, &e);
                let theta = [p.dot(&e.0), p.dot(&e.1), t[0], t[1], radius, h];
                let residuals = |th: &[f64]| {
                    let a = axis_of([th[2], th[3]], &reference, &e);
                    let point = e.0 * th[0] + e.1 * th[1];
                    // The axis through `point` (⊥ reference) and the centre at height `h`.
                    let c = point + a * (th[5] / a.dot(&reference));
                    inliers
                        .iter()
                        .flat_map(|d| {
                            let v = d - c;
                            let along = v.dot(&a);
                            [along, (v - a * along).norm() - th[4]]
                        })
                        .collect::<Vec<f64>>()
                };
                let cov = covariance(&theta, residuals, sigma)?;
                Some(Self::with_floors(
                    ModelKind::Revolute,
                    reference,
                    e.0,
                    &theta,
                    cov,
                    &visit_floors(ModelKind::Revolute),
                ))
            }
            ArticulationModel::Prismatic { origin, direction } => {
                let reference = canonical(&direction);
                let e = basis(&reference, normal);
                // Direction tilts, and the line's offset across it (a nuisance).
                let theta = [0.0, 0.0, 0.0, 0.0];
                let residuals = |th: &[f64]| {
                    let d = axis_of([th[0], th[1]], &reference, &e);
                    let o = origin + e.0 * th[2] + e.1 * th[3];
                    inliers
                        .iter()
                        .flat_map(|p| {
                            let v = p - o;
                            let w = v - d * v.dot(&d);
                            [w.dot(&e.0), w.dot(&e.1)]
                        })
                        .collect::<Vec<f64>>()
                };
                let cov = covariance(&theta, residuals, sigma)?;
                let marginal = cov.view((0, 0), (2, 2)).into_owned();
                Some(Self::with_floors(
                    ModelKind::Prismatic,
                    reference,
                    e.0,
                    &theta[..2],
                    marginal,
                    &visit_floors(ModelKind::Prismatic),
                ))
            }
        }
    }

    fn with_floors(
        kind: ModelKind,
        reference: Vector3<f64>,
        tangent: Vector3<f64>,
        theta: &[f64],
        mut cov: DMatrix<f64>,
        floors: &[f64],
    ) -> DoorPosterior {
        for (i, f) in floors.iter().enumerate() {
            cov[(i, i)] += f * f;
        }
        DoorPosterior {
            kind,
            reference,
            tangent,
            mean: theta.to_vec(),
            covariance: cov.transpose().as_slice().to_vec(),
            visits: 1,
        }
    }

    /// `other`'s mean and covariance in this posterior's chart (reference and basis):
    /// the parameters are mapped exactly, the covariance through the map's Jacobian.
    fn in_chart_of(&self, other: &DoorPosterior) -> Option<(DVector<f64>, DMatrix<f64>)> {
        if other.kind != self.kind || other.dim() != self.dim() {
            return None;
        }
        let (mine, theirs) = (self.basis(), other.basis());
        let map = |th: &[f64]| -> Vec<f64> {
            let ti = other.tilt_at();
            let a = axis_of([th[ti], th[ti + 1]], &other.reference, &theirs);
            let t = tilt(&a, &self.reference, &mine);
            match self.kind {
                ModelKind::Revolute => {
                    // The centre, then the same line's crossing of this chart's plane.
                    let point = theirs.0 * th[0] + theirs.1 * th[1];
                    let c = point + a * (th[5] / a.dot(&other.reference));
                    let a = if a.dot(&self.reference) < 0.0 { -a } else { a };
                    let h = c.dot(&self.reference);
                    let crossing = c - a * (h / a.dot(&self.reference));
                    vec![
                        crossing.dot(&mine.0),
                        crossing.dot(&mine.1),
                        t[0],
                        t[1],
                        th[4],
                        h,
                    ]
                }
                _ => vec![t[0], t[1]],
            }
        };
        let n = self.dim();
        let mean = DVector::from_vec(map(&other.mean));
        let mut jac = DMatrix::zeros(n, n);
        for j in 0..n {
            let step = 1e-6;
            let (mut up, mut down) = (other.mean.clone(), other.mean.clone());
            up[j] += step;
            down[j] -= step;
            let (fu, fd) = (map(&up), map(&down));
            for i in 0..n {
                jac[(i, j)] = (fu[i] - fd[i]) / (2.0 * step);
            }
        }
        let cov = &jac * other.covariance_matrix() * jac.transpose();
        mean.iter().all(|v| v.is_finite()).then_some((mean, cov))
    }

    /// This posterior refined by another opening's (information form); `None` when they are
    /// of different kinds or a covariance is singular.
    pub fn fused(&self, other: &DoorPosterior) -> Option<DoorPosterior> {
        let (m2, c2) = self.in_chart_of(other)?;
        let i1 = self.covariance_matrix().try_inverse()?;
        let i2 = c2.try_inverse()?;
        let info = &i1 + &i2;
        let cov = info.clone().try_inverse()?;
        let mean = &cov * (&i1 * DVector::from_column_slice(&self.mean) + &i2 * m2);
        let cov = (&cov + cov.transpose()) * 0.5;
        Some(DoorPosterior {
            kind: self.kind,
            reference: self.reference,
            tangent: self.tangent,
            mean: mean.as_slice().to_vec(),
            covariance: cov.transpose().as_slice().to_vec(),
            visits: self.visits + other.visits,
        })
    }

    /// Indices of the parameters compared for `geometry`.
    fn compared(&self, geometry: Geometry) -> &'static [usize] {
        match (self.kind, geometry) {
            (ModelKind::Revolute, Geometry::Axis) => &[0, 1, 2, 3],
            (ModelKind::Revolute, Geometry::Kind) => &[0, 2, 3],
            _ => &[0, 1],
        }
    }

    /// Squared Mahalanobis distance between the two geometries (both covariances), `None`
    /// when they cannot be compared (other kinds, singular).
    pub fn distance(&self, other: &DoorPosterior, geometry: Geometry) -> Option<f64> {
        let (m2, c2) = self.in_chart_of(other)?;
        let idx = self.compared(geometry);
        let k = idx.len();
        let c1 = self.covariance_matrix();
        let diff = DVector::from_iterator(k, idx.iter().map(|&i| self.mean[i] - m2[i]));
        let floor = |i: usize| match (geometry, self.kind, i) {
            (Geometry::Axis, _, _) => 0.0,
            (Geometry::Kind, ModelKind::Revolute, 0) => KIND_FLOOR_M * KIND_FLOOR_M,
            (Geometry::Kind, _, _) => KIND_FLOOR_RAD * KIND_FLOOR_RAD,
        };
        // The visit floors are how far one door moves between visits in the map (the
        // robot's localisation among them); doors of one kind compared in their own handle
        // frames have `KIND_FLOOR_*` instead, so each side's visit floor (`floor² / visits`)
        // is taken out, down to a tenth of its variance at most.
        let visit = visit_floors(self.kind);
        let without_visits = |var: f64, visits: usize, i: usize| match geometry {
            Geometry::Axis => var,
            Geometry::Kind => {
                let f = visit.get(i).copied().unwrap_or(0.0);
                (var - f * f / visits.max(1) as f64).max(0.1 * var)
            }
        };
        let s = DMatrix::from_fn(k, k, |a, b| {
            let (i, j) = (idx[a], idx[b]);
            if a == b {
                without_visits(c1[(i, i)], self.visits, i)
                    + without_visits(c2[(i, i)], other.visits, i)
                    + floor(i)
            } else {
                c1[(i, j)] + c2[(i, j)]
            }
        });
        let d2 = (diff.transpose() * s.try_inverse()? * &diff)[(0, 0)];
        d2.is_finite().then_some(d2)
    }

    /// True when the geometry agrees with `other`'s within the 0.999 quantile.
    pub fn agrees_with(&self, other: &DoorPosterior, geometry: Geometry) -> bool {
        self.distance(other, geometry)
            .is_some_and(|d2| d2 <= CHI2_999[self.compared(geometry).len()])
    }

    /// True when the openings' own data know every compared parameter to
    /// [`DETERMINED_SD`]. The repeatability floor is taken out first (its share of the
    /// variance, `floor² / visits`): it is there however long the arc, and it says how
    /// much a door moves between visits, not whether the data placed the hinge.
    pub fn is_determined(&self, geometry: Geometry) -> bool {
        let floors = visit_floors(self.kind);
        self.compared(geometry).iter().all(|&i| {
            let floor = floors.get(i).copied().unwrap_or(0.0);
            let own =
                self.covariance[i * self.dim() + i] - floor * floor / self.visits.max(1) as f64;
            own.max(0.0).sqrt() <= DETERMINED_SD
        })
    }

    /// This posterior's mean in `other`'s chart (its reference and tangent basis): the
    /// parameters of two openings compared component by component.
    pub fn mean_in_chart_of(&self, other: &DoorPosterior) -> Option<Vec<f64>> {
        other
            .in_chart_of(self)
            .map(|(mean, _)| mean.as_slice().to_vec())
    }

    /// `model` (same kind, same frame) with its geometry replaced by this posterior's
    /// mean: the hinge line and radius, or the slide direction. Where `q = 0` lies and the
    /// line's position across a slide come from `model`.
    pub fn applied_to(&self, model: &ArticulationModel) -> Option<ArticulationModel> {
        let axis = self.axis();
        match (*model, self.kind) {
            (ArticulationModel::Revolute { reference, .. }, ModelKind::Revolute) => {
                let e = self.basis();
                let point = e.0 * self.mean[0] + e.1 * self.mean[1];
                let center = point + axis * (self.mean[5] / axis.dot(&self.reference));
                let r = reference - axis * reference.dot(&axis);
                let reference = if r.norm() > 1e-9 {
                    r.normalize()
                } else {
                    reference
                };
                Some(ArticulationModel::Revolute {
                    center,
                    axis: if axis.dot(&model_axis(model)) < 0.0 {
                        -axis
                    } else {
                        axis
                    },
                    radius: self.mean[4],
                    reference,
                })
            }
            (ArticulationModel::Prismatic { origin, direction }, ModelKind::Prismatic) => {
                Some(ArticulationModel::Prismatic {
                    origin,
                    direction: if axis.dot(&direction) < 0.0 {
                        -axis
                    } else {
                        axis
                    },
                })
            }
            _ => None,
        }
    }
}

fn model_axis(model: &ArticulationModel) -> Vector3<f64> {
    match model {
        ArticulationModel::Revolute { axis, .. } => *axis,
        ArticulationModel::Prismatic { direction, .. } => *direction,
        ArticulationModel::Rigid { .. } => Vector3::z(),
    }
}

/// `σ² (JᵀJ)⁻¹` at `theta` for the residual function (numeric central-difference Jacobian);
/// `None` when the residuals do not determine the parameters.
fn covariance(
    theta: &[f64],
    residuals: impl Fn(&[f64]) -> Vec<f64>,
    sigma: f64,
) -> Option<DMatrix<f64>> {
    let n = theta.len();
    let m = residuals(theta).len();
    if m < n {
        return None;
    }
    let mut jac = DMatrix::zeros(m, n);
    for j in 0..n {
        let step = 1e-6;
        let (mut up, mut down) = (theta.to_vec(), theta.to_vec());
        up[j] += step;
        down[j] -= step;
        let (fu, fd) = (residuals(&up), residuals(&down));
        for i in 0..m {
            jac[(i, j)] = (fu[i] - fd[i]) / (2.0 * step);
        }
    }
    let info = jac.transpose() * jac;
    let cov = info.try_inverse()? * (sigma * sigma);
    (cov.iter().all(|v| v.is_finite()) && (0..n).all(|i| cov[(i, i)] >= 0.0)).then_some(cov)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Isometry3;

    use crate::learning::synthetic::{observe, Mechanism, Observation};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn door(radius: f64, grasp_height: f64) -> ArticulationModel {
        ArticulationModel::Revolute {
            center: Vector3::new(1.0, 2.0, grasp_height),
            axis: Vector3::z(),
            radius,
            reference: Vector3::x(),
        }
    }

    fn opening(model: &ArticulationModel, q_end: f64, seed: u64) -> Vec<Vector3<f64>> {
        let obs = Observation {
            count: 40,
            sigma: 0.004,
            outlier_ratio: 0.0,
            outlier_extent: 0.0,
        };
        observe(model, q_end, &obs, &mut ChaCha8Rng::seed_from_u64(seed))
    }

    #[test]
    fn visits_shrink_the_uncertainty_and_grasp_points_do_not_part_one_door() {
        let normal = Vector3::x();
        let first = door(0.75, 1.0);
        let a = DoorPosterior::from_fit(&first, &opening(&first, 1.2, 1), 0.004, &normal).unwrap();
        // The same hinge grasped 4 cm further along the lever and 3 cm lower.
        let second = door(0.79, 0.97);
        let b =
            DoorPosterior::from_fit(&second, &opening(&second, 1.0, 2), 0.004, &normal).unwrap();
        assert!(
            a.agrees_with(&b, Geometry::Axis),
            "{:?}",
            a.distance(&b, Geometry::Axis)
        );
        let fused = a.fused(&b).unwrap();
        assert_eq!(fused.visits, 2);
        assert!(fused.sd(0) < a.sd(0) && fused.sd(4) < a.sd(4), "{fused:?}");
        let (r, _) = fused.radius().unwrap();
        assert!(r > 0.75 && r < 0.79, "{r}");
        // Another hinge 40 cm away is another door (closer than a few repeatability
        // floors, `VISIT_FLOOR_HINGE_M`, one visit cannot tell).
        let elsewhere = ArticulationModel::Revolute {
            center: Vector3::new(1.4, 2.0, 1.0),
            axis: Vector3::z(),
            radius: 0.75,
            reference: Vector3::x(),
        };
        let c = DoorPosterior::from_fit(&elsewhere, &opening(&elsewhere, 1.2, 3), 0.004, &normal)
            .unwrap();
        assert!(!a.agrees_with(&c, Geometry::Axis));
        // The mean model keeps the hinge where the openings put it.
        let m = fused.applied_to(&first).unwrap();
        let ArticulationModel::Revolute { center, axis, .. } = m else {
            panic!("{m:?}")
        };
        assert!(
            (center.xy() - Vector3::new(1.0, 2.0, 0.0).xy()).norm() < 0.01,
            "{center}"
        );
        assert!(axis.z > 0.999, "{axis}");
    }

    #[test]
    fn a_short_arc_is_uncertain_and_a_drawer_is_a_direction() {
        let normal = Vector3::x();
        let model = door(0.75, 1.0);
        let short =
            DoorPosterior::from_fit(&model, &opening(&model, 0.17, 4), 0.004, &normal).unwrap();
        let long =
            DoorPosterior::from_fit(&model, &opening(&model, 1.4, 5), 0.004, &normal).unwrap();
        assert!(
            short.sd(4) > 3.0 * long.sd(4),
            "{} {}",
            short.sd(4),
            long.sd(4)
        );
        assert!(!short.is_determined(Geometry::Axis));
        let drawer = Mechanism::Prismatic.model(&Isometry3::identity());
        let pts = opening(&drawer, 0.3, 6);
        let p = DoorPosterior::from_fit(&drawer, &pts, 0.004, &normal).unwrap();
        assert_eq!(p.mean.len(), 2);
        assert!(p.is_determined(Geometry::Axis));
        assert!(p.agrees_with(&p.clone(), Geometry::Kind));
        assert!(p.distance(&long, Geometry::Axis).is_none(), "kinds differ");
    }
}

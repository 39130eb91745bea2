//! The handle's orientation as evidence for the kinematic model (Sturm et al. fit
//! full poses; positions alone cannot tell a short arc from its chord).
//!
//! A rigidly held handle turns with its door: at configuration `q` a revolute model
//! predicts the orientation `R(q) = Rot(n, q) R_ref`, a prismatic or rigid one a
//! constant `R_ref`. The orientation residual of an observation `Rᵢ` is the angle
//! of `R_ref⁻¹ Rot(n, −qᵢ) Rᵢ`; inliers are modelled as an isotropic Gaussian on
//! the rotation vector (σ_rot per axis), outliers as uniform on SO(3).

use nalgebra::{Matrix5, UnitQuaternion, Vector3, Vector5};

use super::models::{any_perpendicular, ArticulationModel};

/// Volume of SO(3) under the metric whose geodesic distance is the rotation
/// angle (`8π²`): the density of a uniformly random orientation is its inverse.
pub const SO3_VOLUME: f64 = 8.0 * std::f64::consts::PI * std::f64::consts::PI;

/// The rotation the model applies to the handle between configuration 0 and `q`.
pub fn rotation_at(model: &ArticulationModel, q: f64) -> UnitQuaternion<f64> {
    match model {
        ArticulationModel::Revolute { axis, .. } => {
            UnitQuaternion::from_scaled_axis(axis.normalize() * q)
        }
        _ => UnitQuaternion::identity(),
    }
}

/// Weighted mean of rotations (normalised sum of sign-aligned quaternions, the
/// chordal L2 mean). `None` when no weight is positive.
fn mean_rotation(
    rotations: impl Iterator<Item = (UnitQuaternion<f64>, f64)>,
) -> Option<UnitQuaternion<f64>> {
    let mut sum = nalgebra::Quaternion::new(0.0, 0.0, 0.0, 0.0);
    let mut first: Option<nalgebra::Quaternion<f64>> = None;
    for (r, w) in rotations {
        if w <= 0.0 {
            continue;
        }
        let q = *r.quaternion();
        let reference = *first.get_or_insert(q);
        let aligned = if q.dot(&reference) < 0.0 { -q } else { q };
        sum += aligned * w;
    }
    (sum.norm() > 1e-12).then(|| UnitQuaternion::from_quaternion(sum))
}

/// Orientation residuals (radians) of every observation under `model`, given each
/// observation's configuration `configs[i]` and a mask of the observations trusted
/// to estimate the reference orientation (`trusted[i] > ½`; all when none is).
pub fn orientation_residuals(
    model: &ArticulationModel,
    orientations: &[UnitQuaternion<f64>],
    configs: &[f64],
    trusted: &[f64],
    out: &mut Vec<f64>,
) {
    let undo = |i: usize| rotation_at(model, -configs.get(i).copied().unwrap_or(0.0));
    let at_zero = |i: usize| undo(i) * orientations[i];
    let mut reference =
        mean_rotation((0..orientations.len()).map(|i| (at_zero(i), f64::from(trusted[i] > 0.5))));
    if reference.is_none() {
        reference = mean_rotation((0..orientations.len()).map(|i| (at_zero(i), 1.0)));
    }
    out.clear();
    let Some(reference) = reference else {
        out.resize(orientations.len(), 0.0);
        return;
    };
    let inverse = reference.inverse();
    out.extend((0..orientations.len()).map(|i| (inverse * at_zero(i)).angle()));
}

/// Per-observation inlier log-densities of poses under a revolute model, with the
/// latent angle integrated out. With `δᵢ` the angle offset from the middle of the
/// travelled range as the position shows it (noise σ/r) and `ωᵢ = log(Rᵢ R_c⁻¹)`
/// the rotation from the orientation at the middle (its component along the axis
/// `ω∥`, noise σ_rot, the rest `ω⊥`):
/// `p = N₂(e⊥; σ) · N₂(ω⊥; σ_rot) · N(δ − ω∥; σ²/r² + σ_rot²) / r · U_s(q*)`,
/// where `q*` is the precision-weighted angle and `U_s` the uniform over the range
/// `±half_ranges[i]` of the observation's stretch blurred by the combined deviation `s`.
#[allow(clippy::too_many_arguments)]
pub fn revolute_pose_log_densities(
    model: &ArticulationModel,
    orientations: &[UnitQuaternion<f64>],
    cross_track: &[f64],
    offsets: &[f64],
    half_ranges: &[f64],
    trusted: &[f64],
    params: &super::FitParams,
    out: &mut Vec<f64>,
) {
    use super::mixture::{log_gaussian_normaliser, log_uniform_blurred};
    let ArticulationModel::Revolute { axis, radius, .. } = model else {
        return;
    };
    let axis = axis.normalize();
    let at_middle =
        |i: usize| UnitQuaternion::from_scaled_axis(axis * -offsets[i]) * orientations[i];
    let middle = mean_rotation((0..orientations.len()).map(|i| (at_middle(i), trusted[i])))
        .or_else(|| mean_rotation((0..orientations.len()).map(|i| (at_middle(i), 1.0))));
    out.clear();
    let Some(middle) = middle else {
        return;
    };
    let middle_inverse = middle.inverse();
    let (sigma, sigma_rot) = (params.sigma, params.sigma_rotation);
    let var_angle_pos = (sigma / radius) * (sigma / radius);
    let var_rot = sigma_rot * sigma_rot;
    let var_disagree = var_angle_pos + var_rot;
    let var_combined = 1.0 / (1.0 / var_angle_pos + 1.0 / var_rot);
    let constant = log_gaussian_normaliser(2, sigma)
        + log_gaussian_normaliser(2, sigma_rot)
        + log_gaussian_normaliser(1, var_disagree.sqrt())
        - radius.ln();
    out.extend((0..orientations.len()).map(|i| {
        let omega = (orientations[i] * middle_inverse).scaled_axis();
        let along = omega.dot(&axis);
        let off_axis = (omega - axis * along).norm_squared();
        let delta = offsets[i];
        let q_star = var_combined * (delta / var_angle_pos + along / var_rot);
        let e = cross_track[i];
        constant
            - 0.5 * e * e / (sigma * sigma)
            - 0.5 * off_axis / var_rot
            - 0.5 * (delta - along) * (delta - along) / var_disagree
            + log_uniform_blurred(q_star, half_ranges[i], var_combined.sqrt())
    }));
}

/// A revolute model from poses (weighted least squares, closed form): with `R̄` the
/// mean orientation, the rotation vectors `ωᵢ = log(Rᵢ R̄⁻¹)` of a turning handle lie
/// on a line through the origin along the hinge axis `n` (their principal direction,
/// centred so that noise in any single pose does not tilt it), each observation's
/// angle is `θᵢ = ωᵢ·n`, and then the circle is linear:
/// `pᵢ = c + cos θᵢ w + sin θᵢ (n × w)` with `w ⊥ n`, `r = |w|`.
///
/// `samples` yields `(index, weight)`. `None` when the orientations do not turn
/// enough to fix the axis, the system is singular, or `r > max_radius`.
pub fn revolute_from_poses(
    points: &[Vector3<f64>],
    orientations: &[UnitQuaternion<f64>],
    samples: impl Iterator<Item = (usize, f64)> + Clone,
    max_radius: f64,
) -> Option<ArticulationModel> {
    let mean = mean_rotation(samples.clone().map(|(i, w)| (orientations[i], w)))?;
    let mean_inverse = mean.inverse();
    let turn = |i: usize| (orientations[i] * mean_inverse).scaled_axis();
    let mut weight_sum = 0.0;
    let mut centroid = Vector3::zeros();
    for (i, w) in samples.clone().filter(|&(_, w)| w > 0.0) {
        centroid += turn(i) * w;
        weight_sum += w;
    }
    if weight_sum <= 0.0 {
        return None;
    }
    centroid /= weight_sum;
    // Axis: dominant eigenvector of the weighted scatter of the rotation vectors.
    let mut scatter = nalgebra::Matrix3::zeros();
    let mut largest_turn: f64 = 0.0;
    for (i, w) in samples.clone().filter(|&(_, w)| w > 0.0) {
        let omega = turn(i) - centroid;
        largest_turn = largest_turn.max(omega.norm());
        scatter += omega * omega.transpose() * w;
    }
    if largest_turn < 1e-3 {
        return None;
    }
    let eigen = scatter.symmetric_eigen();
    let (k, _) = eigen
        .eigenvalues
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let axis: Vector3<f64> = eigen.eigenvectors.column(k).normalize();
    let u = any_perpendicular(&axis);
    let v = axis.cross(&u);
    // Unknowns x = (c, a, b) with w = a u + b v, so n × w = a v − b u.
    let mut normal = Matrix5::<f64>::zeros();
    let mut rhs = Vector5::<f64>::zeros();
    let mut total = 0.0;
    for (i, w) in samples {
        if w <= 0.0 {
            continue;
        }
        let theta = turn(i).dot(&axis);
        let (s, c) = theta.sin_cos();
        let da = u * c + v * s;
        let db = v * c - u * s;
        for row in 0..3 {
            let jac = Vector5::new(
                f64::from(row == 0),
                f64::from(row == 1),
                f64::from(row == 2),
                da[row],
                db[row],
            );
            normal += jac * jac.transpose() * w;
            rhs += jac * (points[i][row] * w);
        }
        total += w;
    }
    if total <= 0.0 {
        return None;
    }
    let solution = normal.cholesky()?.solve(&rhs);
    let centre_base = Vector3::new(solution[0], solution[1], solution[2]);
    let w_vec = u * solution[3] + v * solution[4];
    let radius = w_vec.norm();
    if !(radius.is_finite() && radius > 1e-6 && radius <= max_radius) {
        return None;
    }
    Some(ArticulationModel::Revolute {
        center: centre_base,
        axis,
        radius,
        reference: w_vec / radius,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn door(
        n: usize,
        arc: f64,
    ) -> (
        ArticulationModel,
        Vec<Vector3<f64>>,
        Vec<UnitQuaternion<f64>>,
    ) {
        let model = ArticulationModel::Revolute {
            center: Vector3::new(0.2, 0.5, 0.9),
            axis: Vector3::z(),
            radius: 0.7,
            reference: Vector3::new(0.0, -1.0, 0.0),
        };
        let start = UnitQuaternion::from_euler_angles(0.1, -0.3, 1.2);
        let qs: Vec<f64> = (0..n).map(|i| arc * i as f64 / (n - 1) as f64).collect();
        let points = qs.iter().map(|&q| model.point_at(q)).collect();
        let rots = qs.iter().map(|&q| rotation_at(&model, q) * start).collect();
        (model, points, rots)
    }

    #[test]
    fn a_short_arc_is_recovered_from_poses() {
        let (_, points, rots) = door(10, 10f64.to_radians());
        let fit = revolute_from_poses(&points, &rots, (0..10).map(|i| (i, 1.0)), 2.0).unwrap();
        let ArticulationModel::Revolute { radius, axis, .. } = fit else {
            panic!("not revolute")
        };
        assert!((radius - 0.7).abs() < 1e-9, "radius {radius}");
        assert!(axis.cross(&Vector3::z()).norm() < 1e-9);
        for p in &points {
            assert!(fit.residual(p) < 1e-9);
        }
    }

    #[test]
    fn orientation_residuals_vanish_on_the_true_model_and_not_on_a_line() {
        let (model, points, rots) = door(20, 0.5);
        let configs: Vec<f64> = points.iter().map(|p| model.configuration(p)).collect();
        let mut out = Vec::new();
        orientation_residuals(&model, &rots, &configs, &[1.0; 20], &mut out);
        assert!(out.iter().all(|e| *e < 1e-9));
        let line = ArticulationModel::Prismatic {
            origin: points[0],
            direction: (points[19] - points[0]).normalize(),
        };
        orientation_residuals(&line, &rots, &configs, &[1.0; 20], &mut out);
        assert!(out.iter().cloned().fold(0.0, f64::max) > 0.2);
    }

    #[test]
    fn a_translating_handle_gives_no_axis() {
        let points: Vec<Vector3<f64>> = (0..5).map(|i| Vector3::x() * i as f64 * 0.1).collect();
        let rots = vec![UnitQuaternion::identity(); 5];
        assert!(revolute_from_poses(&points, &rots, (0..5).map(|i| (i, 1.0)), 2.0).is_none());
    }
}

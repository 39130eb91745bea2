//! MLESAC fitting of one candidate model (thesis 6.4): hypotheses from minimal
//! samples, each scored by the EM-fitted mixture log-likelihood; the best is
//! refined by weighted least squares on its soft inliers.

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::hypotheses::{circle_through, line_through, rigid_from};
use super::mixture::{fit_mixture_log, log_gaussian_normaliser, log_uniform_blurred, MixtureFit};
use super::models::{
    any_perpendicular, unwrap_angle, ArticulationModel, ModelKind, TravelledRange,
};
use super::orientation::{
    orientation_residuals, revolute_from_poses, revolute_pose_log_densities, SO3_VOLUME,
};
use super::params::FitParams;
use super::refine::{refine_prismatic, refine_revolute, refine_rigid};
use super::LearningError;
use crate::geometry::wrap_angle;

/// One model fitted to a trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelFit {
    /// The parameters; `q = 0` at the first inlier, `q` grows with time.
    pub model: ArticulationModel,
    /// Maximised mixture log-likelihood `log L(D | M, θ̂)`.
    pub log_likelihood: f64,
    /// Inlier mixing coefficient γ (outlier ratio `1 − γ`).
    pub gamma: f64,
    /// Smallest and largest configuration over the inliers (metres or radians).
    pub q_min: f64,
    pub q_max: f64,
    /// Configuration of the last inlier: how far the door was opened.
    pub q_last: f64,
    /// Observations used, and how many of them are inliers (`zᵢ > ½`).
    pub observations: usize,
    pub inliers: usize,
    /// Observations in each travelled stretch (opening) of a moving model: one
    /// stretch for one opening, more for trajectories merged from several; none for
    /// the rigid model. Each stretch has its own range `[q_min, q_max]`.
    #[serde(default)]
    pub stretch_observations: Vec<usize>,
}

/// Checks that every observation is finite.
pub fn check_finite(points: &[Vector3<f64>]) -> Result<(), LearningError> {
    match points.iter().position(|p| !p.iter().all(|x| x.is_finite())) {
        Some(index) => Err(LearningError::NonFinite { index }),
        None => Ok(()),
    }
}

/// Scratch buffers reused across hypotheses so the inner loop does not allocate.
struct Scratch {
    residuals: Vec<f64>,
    density: Vec<f64>,
    weights: Vec<f64>,
    raw: Vec<f64>,
    steps: Vec<f64>,
    rotation: Vec<f64>,
    trusted: Vec<f64>,
    log_density: Vec<f64>,
    half_widths: Vec<f64>,
    ranges: RangeScratch,
}

/// The travelled stretches of a hypothesis and the buffers that find them.
#[derive(Default)]
struct RangeScratch {
    segments: Vec<TravelledRange>,
    segment_of: Vec<usize>,
    configs: Vec<f64>,
    steps: Vec<f64>,
}

/// The travelled stretch of each opening under a 1-DOF hypothesis. Candidates are
/// the observations within 3σ of the model, in time order; one counts when its
/// configuration is within a step of its predecessor's or successor's candidate — a
/// door moves continuously, so an outlier that merely lies near the model's
/// continuation is isolated and does not stretch the range. A step is at most
/// `max(5 cm, 2.5 × median step)` of travel. Openings are the index ranges from
/// each of `opening_starts` to the next (a merged experience holds several); every
/// observation belongs to the stretch of its opening.
fn travelled_ranges(
    model: &ArticulationModel,
    raw_configs: &[f64],
    residuals: &[f64],
    opening_starts: &[usize],
    sigma: f64,
    s: &mut RangeScratch,
) {
    s.segments.clear();
    s.segment_of.clear();
    let metres_per_unit = match model {
        ArticulationModel::Rigid { .. } => return,
        ArticulationModel::Prismatic { .. } => 1.0,
        ArticulationModel::Revolute { radius, .. } => radius.max(1e-9),
    };
    let n = raw_configs.len();
    let mut bounds: Vec<usize> = opening_starts.iter().copied().filter(|&i| i < n).collect();
    bounds.sort_unstable();
    bounds.dedup();
    if bounds.first() != Some(&0) {
        bounds.insert(0, 0);
    }
    bounds.push(n);
    for w in bounds.windows(2) {
        let (a, b) = (w[0], w[1]);
        let range = opening_range(
            model,
            &raw_configs[a..b],
            &residuals[a..b],
            sigma,
            metres_per_unit,
            s,
        );
        let k = match range {
            Some(r) => {
                s.segments.push(r);
                s.segments.len() - 1
            }
            None => usize::MAX,
        };
        s.segment_of.extend(std::iter::repeat_n(k, b - a));
    }
    // An opening without a stretch of its own borrows the nearest one before it.
    let mut last = usize::MAX;
    for k in s.segment_of.iter_mut() {
        if *k == usize::MAX {
            *k = last;
        } else {
            last = *k;
        }
    }
    let first = s.segment_of.iter().copied().find(|&k| k != usize::MAX);
    if let Some(first) = first {
        for k in s.segment_of.iter_mut().filter(|k| **k == usize::MAX) {
            *k = first;
        }
    } else {
        s.segment_of.clear();
    }
}

/// The travelled range of one opening (see [`travelled_ranges`]).
fn opening_range(
    model: &ArticulationModel,
    raw_configs: &[f64],
    residuals: &[f64],
    sigma: f64,
    metres_per_unit: f64,
    s: &mut RangeScratch,
) -> Option<TravelledRange> {
    let near = 3.0 * sigma;
    let revolute = model.kind() == ModelKind::Revolute;
    s.configs.clear();
    let mut base = None;
    for (&q, &e) in raw_configs.iter().zip(residuals) {
        if e < near {
            let b = *base.get_or_insert(q);
            s.configs
                .push(if revolute { wrap_angle(q - b) } else { q - b });
        }
    }
    let base = base?;
    if s.configs.len() < 2 {
        return None;
    }
    s.steps.clear();
    s.steps
        .extend(s.configs.windows(2).map(|w| (w[1] - w[0]).abs()));
    let mid = s.steps.len() / 2;
    let median_step = *s.steps.select_nth_unstable_by(mid, |a, b| a.total_cmp(b)).1;
    let max_step = (0.05 / metres_per_unit).max(2.5 * median_step);
    let configs = &s.configs;
    let n = configs.len();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, &q) in configs.iter().enumerate() {
        let joined = (i > 0 && (q - configs[i - 1]).abs() <= max_step)
            || (i + 1 < n && (configs[i + 1] - q).abs() <= max_step);
        if joined {
            lo = lo.min(q);
            hi = hi.max(q);
        }
    }
    (lo <= hi).then_some(TravelledRange {
        centre: base + 0.5 * (lo + hi),
        half_width: 0.5 * (hi - lo),
    })
}

/// Scores a hypothesis: per-observation inlier log-densities, then EM.
///
/// Rigid: `N₃(e; σ)`. One degree of freedom: the configuration is uniform over the
/// travelled stretch (length `L`, found by [`travelled_range`]) and observed with
/// isotropic noise, so the density factors into the cross-track `N₂(e⊥; σ)` and the
/// along-track `(Φ((t + L/2)/σ) − Φ((t − L/2)/σ)) / L` at offset `t` from the
/// stretch's middle. With orientations, `N₃(α; σ_rot)` of the orientation residual.
fn score(
    model: &ArticulationModel,
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    opening_starts: &[usize],
    params: &FitParams,
    s: &mut Scratch,
    want_weights: bool,
) -> MixtureFit {
    let inv_two_var = 0.5 / (params.sigma * params.sigma);
    s.residuals.clear();
    s.residuals.extend(points.iter().map(|p| model.residual(p)));
    s.raw.clear();
    if model.kind() == ModelKind::Rigid {
        s.raw.resize(points.len(), 0.0);
        let log_norm = log_gaussian_normaliser(3, params.sigma);
        s.log_density.clear();
        s.log_density
            .extend(s.residuals.iter().map(|e| log_norm - e * e * inv_two_var));
    } else {
        s.raw.extend(points.iter().map(|p| model.configuration(p)));
        travelled_ranges(
            model,
            &s.raw,
            &s.residuals,
            opening_starts,
            params.sigma,
            &mut s.ranges,
        );
        let metres_per_unit = match model {
            ArticulationModel::Revolute { radius, .. } => *radius,
            _ => 1.0,
        };
        let revolute = model.kind() == ModelKind::Revolute;
        // Offsets from the middle of each observation's stretch and the stretch's
        // half-width, in configuration units.
        s.steps.clear();
        s.half_widths.clear();
        for (i, &q) in s.raw.iter().enumerate() {
            let range = s
                .ranges
                .segment_of
                .get(i)
                .and_then(|&k| s.ranges.segments.get(k))
                .copied()
                .unwrap_or(TravelledRange {
                    centre: 0.0,
                    half_width: 0.0,
                });
            s.steps.push(if revolute {
                wrap_angle(q - range.centre)
            } else {
                q - range.centre
            });
            s.half_widths.push(range.half_width);
        }
        s.log_density.clear();
        if let (true, Some(orientations)) = (revolute, orientations) {
            trust_near_model(s, params);
            revolute_pose_log_densities(
                model,
                orientations,
                &s.residuals,
                &s.steps,
                &s.half_widths,
                &s.trusted,
                params,
                &mut s.log_density,
            );
            return mixture(s, true, params, want_weights);
        }
        let log_norm = log_gaussian_normaliser(2, params.sigma);
        for ((&e, &offset), &half) in s.residuals.iter().zip(&s.steps).zip(&s.half_widths) {
            let along = log_uniform_blurred(
                offset * metres_per_unit,
                half * metres_per_unit,
                params.sigma,
            );
            s.log_density.push(log_norm - e * e * inv_two_var + along);
        }
    }
    if let Some(orientations) = orientations {
        // Rigid and prismatic handles keep their orientation.
        trust_near_model(s, params);
        orientation_residuals(model, orientations, &s.raw, &s.trusted, &mut s.rotation);
        let log_norm = log_gaussian_normaliser(3, params.sigma_rotation);
        let inv_two_var_rot = 0.5 / (params.sigma_rotation * params.sigma_rotation);
        for (d, a) in s.log_density.iter_mut().zip(&s.rotation) {
            *d += log_norm - a * a * inv_two_var_rot;
        }
    }
    mixture(s, orientations.is_some(), params, want_weights)
}

/// Marks the observations within 3σ of the model, which estimate its orientation.
fn trust_near_model(s: &mut Scratch, params: &FitParams) {
    let near = 3.0 * params.sigma;
    s.trusted.clear();
    s.trusted
        .extend(s.residuals.iter().map(|&e| f64::from(e < near)));
}

/// EM over the log-densities in `s.log_density`; outliers are uniform in the
/// `2 e_max` cube (eq. 6.5 in 3-D) and, with poses, on SO(3).
fn mixture(s: &mut Scratch, poses: bool, params: &FitParams, want_weights: bool) -> MixtureFit {
    let mut log_outlier = -3.0 * (2.0 * params.e_max).ln();
    if poses {
        log_outlier -= SO3_VOLUME.ln();
    }
    let weights = if want_weights {
        Some(&mut s.weights)
    } else {
        None
    };
    fit_mixture_log(&s.log_density, log_outlier, params, &mut s.density, weights)
}

/// One index from each of `k` equal strata of `0..n`: samples spread along the
/// trajectory give well-conditioned lines and circles.
fn stratified_sample(rng: &mut ChaCha8Rng, n: usize, out: &mut [usize]) {
    let k = out.len();
    for (j, slot) in out.iter_mut().enumerate() {
        let lo = j * n / k;
        let hi = ((j + 1) * n / k).max(lo + 1);
        *slot = rng.random_range(lo..hi);
    }
}

/// A hypothesis from a minimal sample. With orientations, every other revolute
/// hypothesis is the circle the sample's poses imply (its axis from how the handle
/// turned), which stays well conditioned on arcs too short for three points.
fn hypothesis(
    kind: ModelKind,
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    idx: &[usize],
    round: usize,
    params: &FitParams,
) -> Option<ArticulationModel> {
    match kind {
        ModelKind::Rigid => Some(rigid_from(&points[idx[0]])),
        ModelKind::Prismatic => line_through(&points[idx[0]], &points[idx[1]]),
        ModelKind::Revolute => match orientations {
            Some(o) if round.is_multiple_of(2) => {
                revolute_from_poses(points, o, idx.iter().map(|&i| (i, 1.0)), params.max_radius)
            }
            _ => circle_through(
                &points[idx[0]],
                &points[idx[1]],
                &points[idx[2]],
                params.max_radius,
            ),
        },
    }
}

fn refine(
    model: &ArticulationModel,
    points: &[Vector3<f64>],
    weights: &[f64],
    params: &FitParams,
) -> Option<ArticulationModel> {
    match model {
        ArticulationModel::Rigid { .. } => refine_rigid(points, weights),
        ArticulationModel::Prismatic { direction, .. } => {
            refine_prismatic(points, weights, direction)
        }
        ArticulationModel::Revolute { .. } => refine_revolute(
            points,
            weights,
            model,
            params.lm_iterations,
            params.max_radius,
        ),
    }
}

/// Fixes the gauge of the parameters so they read naturally: `q = 0` at the
/// first inlier and `q` increasing towards the last inlier (prismatic origin moved
/// onto the first inlier's projection, revolute reference towards it, axis or
/// direction flipped if the motion ran backwards).
fn canonicalize(
    model: ArticulationModel,
    first: &Vector3<f64>,
    last: &Vector3<f64>,
) -> ArticulationModel {
    match model {
        ArticulationModel::Rigid { .. } => model,
        ArticulationModel::Prismatic { origin, direction } => {
            let direction = if (last - first).dot(&direction) < 0.0 {
                -direction
            } else {
                direction
            };
            let origin = origin + direction * (first - origin).dot(&direction);
            ArticulationModel::Prismatic { origin, direction }
        }
        ArticulationModel::Revolute {
            center,
            axis,
            radius,
            ..
        } => {
            let in_plane = |p: &Vector3<f64>| {
                let v = p - center;
                v - axis * v.dot(&axis)
            };
            let (a, b) = (in_plane(first), in_plane(last));
            let axis = if a.cross(&b).dot(&axis) < 0.0 {
                -axis
            } else {
                axis
            };
            let reference = if a.norm() > 1e-12 {
                a.normalize()
            } else {
                any_perpendicular(&axis)
            };
            ArticulationModel::Revolute {
                center,
                axis,
                radius,
                reference,
            }
        }
    }
}

/// Configuration range over inliers, in time order (revolute angles unwrapped).
fn configuration_range(
    model: &ArticulationModel,
    points: &[Vector3<f64>],
    weights: &[f64],
) -> (f64, f64, f64) {
    let mut range: Option<(f64, f64, f64)> = None;
    let mut previous = 0.0;
    for (p, &w) in points.iter().zip(weights) {
        if w <= 0.5 {
            continue;
        }
        let mut q = model.configuration(p);
        if model.kind() == ModelKind::Revolute {
            q = unwrap_angle(q, previous);
        }
        previous = q;
        range = Some(match range {
            None => (q, q, q),
            Some((lo, hi, _)) => (lo.min(q), hi.max(q), q),
        });
    }
    range.unwrap_or((0.0, 0.0, 0.0))
}

/// Fits one model kind by MLESAC + EM, then refines it.
///
/// Hypotheses: every model in `seeds` of this kind (e.g. the previous step's fit),
/// then stratified minimal samples until
/// `h ≥ max(⌈min_hypotheses · s/3⌉, log(1 − confidence) / log(1 − γ̂ˢ))` or `max_hypotheses`,
/// where γ̂ is the best hypothesis' inlier ratio and `s` the sample size.
/// Refinement: `refine_rounds` of (weighted LS with the EM weights, EM), kept while
/// the log-likelihood does not decrease.
pub fn fit_model(
    kind: ModelKind,
    points: &[Vector3<f64>],
    params: &FitParams,
    seeds: &[ArticulationModel],
) -> Result<ModelFit, LearningError> {
    fit_model_to_poses(kind, points, None, &[0], params, seeds)
}

/// As [`fit_model`], with the handle's orientation at every observation as further
/// evidence (see [`super::orientation`]; `None` fits positions only), for
/// observations of one or more openings starting at the indices `opening_starts`
/// (`[0]` for one opening).
pub fn fit_model_to_poses(
    kind: ModelKind,
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    opening_starts: &[usize],
    params: &FitParams,
    seeds: &[ArticulationModel],
) -> Result<ModelFit, LearningError> {
    params.validate()?;
    check_finite(points)?;
    if let Some(o) = orientations {
        if o.len() != points.len() {
            return Err(LearningError::InvalidParameter {
                name: "orientations",
                why: "must be one per position",
            });
        }
        if let Some(index) = o
            .iter()
            .position(|q| !q.coords.iter().all(|x| x.is_finite()))
        {
            return Err(LearningError::NonFinite { index });
        }
    }
    let s = kind.minimal_sample();
    if points.len() < s {
        return Err(LearningError::TooFewObservations {
            model: kind.name(),
            needed: s,
            got: points.len(),
        });
    }
    let n = points.len();
    let mut scratch = Scratch {
        residuals: Vec::with_capacity(n),
        density: Vec::with_capacity(n),
        weights: Vec::with_capacity(n),
        raw: Vec::with_capacity(n),
        steps: Vec::with_capacity(n),
        rotation: Vec::with_capacity(n),
        trusted: Vec::with_capacity(n),
        log_density: Vec::with_capacity(n),
        half_widths: Vec::with_capacity(n),
        ranges: RangeScratch::default(),
    };
    let mut best: Option<(ArticulationModel, MixtureFit)> = None;
    let consider = |m: ArticulationModel,
                    scratch: &mut Scratch,
                    best: &mut Option<(ArticulationModel, MixtureFit)>| {
        if !m.is_finite() {
            return;
        }
        let fit = score(
            &m,
            points,
            orientations,
            opening_starts,
            params,
            scratch,
            false,
        );
        if best
            .as_ref()
            .is_none_or(|(_, b)| fit.log_likelihood > b.log_likelihood)
        {
            *best = Some((m, fit));
        }
    };
    for seed in seeds.iter().filter(|m| m.kind() == kind) {
        consider(*seed, &mut scratch, &mut best);
    }
    let salt = match kind {
        ModelKind::Rigid => 0x5249_4749,
        ModelKind::Prismatic => 0x5052_4953,
        ModelKind::Revolute => 0x5245_564f,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed ^ salt);
    let mut idx = [0usize; 3];
    let idx = &mut idx[..s];
    let log_fail = (1.0 - params.confidence).ln();
    // With exactly s points there is a single sample.
    let max_h = if n == s { 1 } else { params.max_hypotheses };
    // Smaller samples are outlier-free more often: scale the floor by s/3.
    let min_hypotheses = (params.min_hypotheses * s).div_ceil(3);
    for h in 0..max_h {
        if let Some((_, b)) = &best {
            let inlier_sample = b.gamma.powi(s as i32).min(1.0 - 1e-12);
            let needed = (log_fail / (1.0 - inlier_sample).ln()).ceil();
            if h >= min_hypotheses && (h as f64) >= needed {
                break;
            }
        }
        stratified_sample(&mut rng, n, idx);
        if let Some(m) = hypothesis(kind, points, orientations, idx, h, params) {
            consider(m, &mut scratch, &mut best);
        }
    }
    let Some((mut model, _)) = best else {
        return Err(LearningError::Degenerate {
            model: kind.name(),
            why: match kind {
                ModelKind::Prismatic => "all observations coincide",
                _ => "observations are collinear or on a circle larger than max_radius",
            },
        });
    };
    // Refinement rounds: weights from EM, weighted LS, rescore.
    let rescore = |m: &ArticulationModel, scratch: &mut Scratch| {
        score(
            m,
            points,
            orientations,
            opening_starts,
            params,
            scratch,
            true,
        )
    };
    let mut mixture = rescore(&model, &mut scratch);
    for _ in 0..params.refine_rounds {
        let Some(mut candidate) = refine(&model, points, &scratch.weights, params) else {
            break;
        };
        let weights_before = std::mem::take(&mut scratch.weights);
        let mut fit = rescore(&candidate, &mut scratch);
        // With poses, the closed-form circle of the weighted poses competes with the
        // position-only refinement; the better joint likelihood goes on.
        if let (ModelKind::Revolute, Some(o)) = (kind, orientations) {
            let from_poses = revolute_from_poses(
                points,
                o,
                weights_before.iter().copied().enumerate(),
                params.max_radius,
            );
            if let Some(alternative) = from_poses {
                let weights_refined = std::mem::take(&mut scratch.weights);
                let alt_fit = rescore(&alternative, &mut scratch);
                if alt_fit.log_likelihood > fit.log_likelihood {
                    candidate = alternative;
                    fit = alt_fit;
                } else {
                    scratch.weights = weights_refined;
                }
            }
        }
        if fit.log_likelihood + 1e-9 < mixture.log_likelihood {
            scratch.weights = weights_before;
            break;
        }
        let gain = fit.log_likelihood - mixture.log_likelihood;
        model = candidate;
        mixture = fit;
        if gain < 1e-6 {
            break;
        }
    }
    // A circle pressed against the radius bound wants to be larger still: by the rule of
    // `max_radius` such an arc of positions is a straight line, so the revolute model is not
    // a candidate. Observed orientations show a turn directly and keep it.
    if let (ArticulationModel::Revolute { radius, .. }, None) = (model, orientations) {
        if radius >= params.max_radius * (1.0 - 1e-6) {
            return Err(LearningError::Degenerate {
                model: kind.name(),
                why: "the circle runs into max_radius (a straighter path than any hinge makes)",
            });
        }
    }
    let weights = &scratch.weights;
    let first = points
        .iter()
        .zip(weights)
        .find(|(_, &w)| w > 0.5)
        .map(|(p, _)| *p);
    let last = points
        .iter()
        .zip(weights)
        .rev()
        .find(|(_, &w)| w > 0.5)
        .map(|(p, _)| *p);
    if let (Some(first), Some(last)) = (first, last) {
        model = canonicalize(model, &first, &last);
    }
    let (q_min, q_max, q_last) = configuration_range(&model, points, weights);
    let inliers = weights.iter().filter(|&&w| w > 0.5).count();
    scratch.residuals.clear();
    scratch
        .residuals
        .extend(points.iter().map(|p| model.residual(p)));
    scratch.raw.clear();
    scratch
        .raw
        .extend(points.iter().map(|p| model.configuration(p)));
    travelled_ranges(
        &model,
        &scratch.raw,
        &scratch.residuals,
        opening_starts,
        params.sigma,
        &mut scratch.ranges,
    );
    let mut stretch_observations = vec![0; scratch.ranges.segments.len()];
    for &k in &scratch.ranges.segment_of {
        if let Some(count) = stretch_observations.get_mut(k) {
            *count += 1;
        }
    }
    Ok(ModelFit {
        model,
        log_likelihood: mixture.log_likelihood,
        gamma: mixture.gamma,
        q_min,
        q_max,
        q_last,
        observations: n,
        inliers,
        stretch_observations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(n: usize) -> Vec<Vector3<f64>> {
        (0..n)
            .map(|i| {
                let a = i as f64 / (n - 1) as f64 * 1.4;
                Vector3::new(0.6 * a.cos(), 0.6 * a.sin(), 0.9)
            })
            .collect()
    }

    #[test]
    fn revolute_fit_of_a_clean_arc_is_exact() {
        let fit = fit_model(ModelKind::Revolute, &arc(30), &FitParams::default(), &[]).unwrap();
        let ArticulationModel::Revolute {
            center,
            radius,
            axis,
            ..
        } = fit.model
        else {
            panic!()
        };
        assert!((radius - 0.6).abs() < 1e-6);
        assert!((center - Vector3::new(0.0, 0.0, 0.9)).norm() < 1e-6);
        assert!(axis.dot(&Vector3::z()) > 0.999_999);
        assert!(fit.q_min.abs() < 1e-9 && (fit.q_max - 1.4).abs() < 1e-6);
        assert_eq!(fit.inliers, 30);
    }

    #[test]
    fn too_few_points_and_nan_are_errors() {
        let p = FitParams::default();
        assert!(matches!(
            fit_model(ModelKind::Revolute, &arc(30)[..2], &p, &[]),
            Err(LearningError::TooFewObservations { .. })
        ));
        let mut pts = arc(10);
        pts[4].x = f64::NAN;
        assert_eq!(
            fit_model(ModelKind::Prismatic, &pts, &p, &[]),
            Err(LearningError::NonFinite { index: 4 })
        );
        let same = vec![Vector3::new(1.0, 2.0, 3.0); 5];
        assert!(matches!(
            fit_model(ModelKind::Prismatic, &same, &p, &[]),
            Err(LearningError::Degenerate { .. })
        ));
    }

    #[test]
    fn same_seed_same_fit() {
        let p = FitParams::default();
        let a = fit_model(ModelKind::Revolute, &arc(25), &p, &[]).unwrap();
        let b = fit_model(ModelKind::Revolute, &arc(25), &p, &[]).unwrap();
        assert_eq!(a, b);
    }
}

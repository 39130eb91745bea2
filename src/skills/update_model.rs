//! `UpdateModel`: refits the door's kinematic model to the handle trajectory (MLESAC, BIC;
//! thesis ch. 6) with the priors of its class, and outputs the most probable hypothesis
//! that can open it — after a mismatch, the most probable one other than the hypothesis
//! that failed. The trajectory keeps all evidence; ruling out lasts one step.

use std::sync::Arc;

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use crate::bt::{Failure, LeafContext, LeafFuture, Value};
use crate::learning::config::LearnFrom;
use crate::learning::priors::in_handle_frame;
use crate::learning::selection::DECIDED_POSTERIOR;
use crate::learning::Selection;
use crate::learning::{
    learn_poses, learn_with_seeds, ArticulationModel, DoorClass, FitParams, ModelKind,
};

use super::failures::fail;
use super::open_with_tsr::opening_along;
use super::run_scope::RunScope;
use super::values::{trajectory_points, HoldValue, ModelValue, TrajectoryValue};
use super::SkillDef;

/// Observations a fit needs before it replaces the stored door's model or the straight pull.
pub const MIN_OBSERVATIONS: usize = 3;

/// Smallest hinge-to-handle radius of a household door (m): a tighter circle fitted to a
/// short arc is noise, and would overstate the opening angle.
pub const MIN_RADIUS: f64 = 0.15;

/// A hypothesis this probable is not given up after a mismatch when every other one is
/// below [`IMPLAUSIBLE_POSTERIOR`]: the evidence says the door moves this way, so the resistance
/// is the door's limit (or a hard spot), and a step along an implausible model would
/// only corrupt the trajectory.
const CONFIDENT_POSTERIOR: f64 = 0.99;
const IMPLAUSIBLE_POSTERIOR: f64 = 0.01;

/// Refits after following a re-grasped trajectory again along the latest fit, at most.
const REFOLLOW_FITS: usize = 3;
/// A re-followed trajectory that moved less than this (m) needs no refit.
const REFOLLOW_TOLERANCE_M: f64 = 1e-3;

pub const DEF: SkillDef = SkillDef {
    name: "UpdateModel",
    ports: &[
        "hold",
        "trajectory",
        "door_class",
        "prior",
        "mismatch",
        "model",
        "opening",
        "sigma_m",
        "min_radius_m",
    ],
    run,
};

/// The fit of `points` (odom): from the handle's poses where `poses` (index in `points`,
/// measured orientation) carries them, unless the positions merged into a joint fit with a
/// stored experience (the same door's earlier opening explains them better); with
/// [`fit_positions`] otherwise.
fn fit(
    services: &RunScope,
    points: &[Vector3<f64>],
    class: Option<DoorClass>,
    params: &FitParams,
    seeds: &[ArticulationModel],
    anchor: Option<Isometry3<f64>>,
    poses: Option<&[(usize, UnitQuaternion<f64>)]>,
) -> Result<(Selection, Option<(usize, f64)>), Failure> {
    let (selection, merged) = fit_positions(services, points, class, params, seeds, anchor)?;
    let joint = merged.is_some_and(|(_, gain)| gain > 0.0);
    match poses.filter(|p| p.len() >= MIN_OBSERVATIONS && !joint) {
        Some(poses) => {
            let observed: Vec<Vector3<f64>> = poses.iter().map(|(i, _)| points[*i]).collect();
            let orientations: Vec<UnitQuaternion<f64>> = poses.iter().map(|(_, o)| *o).collect();
            let from_poses = learn_poses(&observed, Some(&orientations), params, seeds)
                .map_err(|e| fail("NoModel", e.to_string()))?;
            if services.learn_from == LearnFrom::PosesKind {
                if let Some(mixed) = selection.with_kind_posteriors_of(&from_poses) {
                    return Ok((mixed, merged));
                }
            }
            Ok((from_poses, merged))
        }
        None => Ok((selection, merged)),
    }
}

/// The fit of `points` (odom) with the class's experiences when the grasp frame anchors
/// them: Algorithm 6.2's decision, models brought back to `odom`. Returns the selection
/// and the experience merged with, if any.
fn fit_positions(
    services: &RunScope,
    points: &[Vector3<f64>],
    class: Option<DoorClass>,
    params: &FitParams,
    seeds: &[ArticulationModel],
    anchor: Option<Isometry3<f64>>,
) -> Result<(Selection, Option<(usize, f64)>), Failure> {
    let session = services.memory();
    let learn_error = |e: crate::learning::LearningError| fail("NoModel", e.to_string());
    if let (Some(class), Some(frame)) = (class, anchor) {
        if session.experiences.of_class(class).next().is_some() {
            let local = in_handle_frame(points, &frame);
            let local_seeds: Vec<ArticulationModel> = seeds
                .iter()
                .map(|m| m.transformed(&frame.inverse()))
                .collect();
            let decision = session
                .experiences
                .decide(class, &local, params, &local_seeds)
                .map_err(learn_error)?;
            let mut selection = decision.selection.clone();
            for c in &mut selection.candidates {
                c.fit.model = c.fit.model.transformed(&frame);
            }
            selection.observations = points.len();
            return Ok((
                selection,
                decision.merged_with.map(|i| (i, decision.bic_gain)),
            ));
        }
    }
    drop(session);
    let selection = learn_with_seeds(points, params, seeds).map_err(learn_error)?;
    Ok((selection, None))
}

/// Writes the hypothesis the next step follows and the opening the trajectory shows along
/// it, so `IsDoorOpen` judges the opening along the same model it trusts (the step that
/// produced the trajectory may have followed another one, in other units).
fn set_model(
    services: &RunScope,
    ctx: &LeafContext,
    points: &[Vector3<f64>],
    model: Option<ModelValue>,
) -> Result<(), Failure> {
    let opening = opening_along(model.as_ref().map(|m| &m.model), points);
    services.memory().last_model = Some((model.clone(), opening));
    ctx.set_output("opening", opening)?;
    match model {
        Some(m) => ctx.set_output("model", m),
        None => ctx.set_output("model", Value::Null),
    }
}

fn run(services: Arc<RunScope>, ctx: LeafContext) -> LeafFuture {
    Box::pin(async move {
        let trajectory: TrajectoryValue = ctx.input_opt("trajectory")?.unwrap_or_default();
        let door_class: String = ctx.input("door_class")?;
        let prior: Option<ModelValue> = ctx.input_opt("prior")?;
        let mismatch: bool = ctx.input("mismatch")?;
        let current: Option<ModelValue> = ctx.input_opt("model")?;
        let anchor = match ctx.input_opt::<HoldValue>("hold")?.and_then(|h| h.anchor) {
            Some(pose) => Some(pose.to_isometry()?),
            None => None,
        };
        let params = FitParams {
            sigma: ctx.input("sigma_m")?,
            ..services.fit
        };
        // A failed straight pull is a failed prismatic hypothesis.
        let mut failed =
            mismatch.then(|| current.as_ref().map_or(ModelKind::Prismatic, |m| m.kind()));
        if let (Some(kind), Some(selection)) = (failed, services.memory().selection.as_ref()) {
            let confident = selection.candidates.iter().all(|c| {
                if c.kind() == kind {
                    c.posterior >= CONFIDENT_POSTERIOR
                } else {
                    c.posterior < IMPLAUSIBLE_POSTERIOR
                }
            });
            if confident {
                failed = None;
            }
        }
        services.memory().ruled_out = failed;
        let min_radius: f64 = ctx.input("min_radius_m")?;
        let allowed = |k: ModelKind| k != ModelKind::Rigid && Some(k) != failed;
        let plausible = |m: &ArticulationModel| match m {
            ArticulationModel::Revolute { radius, .. } => *radius >= min_radius,
            _ => true,
        };

        let points = trajectory_points(&trajectory);
        if points.len() < MIN_OBSERVATIONS {
            let keep = current.or(prior).filter(|m| allowed(m.kind()));
            return match (keep, mismatch) {
                (Some(m), _) => set_model(&services, &ctx, &points, Some(m)),
                (None, false) => set_model(&services, &ctx, &points, None),
                (None, true) => Err(fail(
                    "NoModel",
                    format!(
                        "{} observations cannot support another hypothesis",
                        points.len()
                    ),
                )),
            };
        }
        let mut seeds: Vec<ArticulationModel> = Vec::new();
        seeds.extend(prior.iter().map(|m| m.model));
        seeds.extend(current.iter().map(|m| m.model));
        let class = DoorClass::from_name(&door_class);
        // The handle's measured orientations, while the first grasp holds.
        let poses = match services.learn_from {
            LearnFrom::Poses | LearnFrom::PosesKind => services
                .memory()
                .raw_trajectory
                .as_ref()
                .filter(|r| r.written == trajectory && r.points.len() == points.len())
                .and_then(|r| r.poses()),
            LearnFrom::Positions => None,
        };
        let (mut selection, mut merged) = fit(
            &services,
            &points,
            class,
            &params,
            &seeds,
            anchor,
            poses.as_deref(),
        )?;
        // After a re-grasp the followed point depends on the model: follow it again along
        // the motion this fit found, and refit, until the trajectory stays put.
        let raw = services
            .memory()
            .raw_trajectory
            .clone()
            .filter(|r| r.written == trajectory && !r.regrasps.is_empty());
        let mut points = points;
        if let Some(raw) = raw {
            for _ in 0..REFOLLOW_FITS {
                let motion = selection
                    .candidates
                    .iter()
                    .filter(|c| c.kind() != ModelKind::Rigid && plausible(&c.fit.model))
                    .max_by(|a, b| a.posterior.total_cmp(&b.posterior))
                    .map(|c| c.fit.model);
                let refollowed = raw.followed(motion.as_ref());
                let moved = refollowed
                    .iter()
                    .zip(&points)
                    .map(|(a, b)| (a - b).norm())
                    .fold(0.0, f64::max);
                if moved < REFOLLOW_TOLERANCE_M {
                    break;
                }
                points = refollowed;
                (selection, merged) =
                    fit(&services, &points, class, &params, &seeds, anchor, None)?;
            }
        }

        let mut ranked: Vec<_> = selection
            .candidates
            .iter()
            .filter(|c| allowed(c.kind()) && plausible(&c.fit.model))
            .collect();
        ranked.sort_by(|a, b| b.posterior.total_cmp(&a.posterior));
        let mut chosen = ranked.first().copied();
        // When the data cannot decide, the door's stored model is kept rather than a
        // confident wrong one.
        let undecided = chosen.is_some_and(|best| best.posterior < DECIDED_POSTERIOR);
        let safer = prior.as_ref().map(|m| m.kind()).filter(|&k| allowed(k));
        if let (true, Some(kind)) = (undecided, safer) {
            chosen = ranked.iter().copied().find(|c| c.kind() == kind).or(chosen);
        }
        let rigid_best = selection.best == ModelKind::Rigid;
        {
            let mut memory = services.memory();
            memory.prior_used = merged;
            if let Some(c) = chosen.filter(|_| !rigid_best) {
                memory
                    .model_history
                    .push((points.len(), c.kind(), services.robot.clock.now()));
            }
            memory.selection = Some(selection.clone());
        }
        match chosen {
            // The handle has barely moved: no hypothesis beats standing still yet.
            _ if rigid_best && !mismatch => {
                let keep = current.or(prior).filter(|m| allowed(m.kind()));
                set_model(&services, &ctx, &points, keep)
            }
            Some(c) => set_model(
                &services,
                &ctx,
                &points,
                Some(ModelValue {
                    model: c.fit.model,
                    posterior: c.posterior,
                    observations: points.len(),
                }),
            ),
            None => Err(fail(
                "NoModel",
                format!(
                    "every hypothesis is ruled out ({} observations)",
                    points.len()
                ),
            )),
        }
    })
}

//! `jamb learn FILE...`: learns the kinematic model of each handle trajectory
//! and prints one JSON object a line.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use nalgebra::{UnitQuaternion, Vector3};
use serde_json::{json, Map, Value};

use crate::learning::config::LearningConfig;
use crate::learning::trajectory::read_trajectory;
use crate::learning::{
    ArticulationModel, DoorClass, ExperienceStore, FitParams, ModelKind, Selection,
};
use crate::semantic_map::SemanticMap;

/// Learn door kinematic models from handle trajectories.
///
/// Each FILE holds one observation a line (`x y z` or `x y z qx qy qz qw`, `#`
/// comments). Prints per file: the selected model, every candidate's parameters,
/// log-likelihood, BIC and posterior, the inlier ratio γ and the fitting time.
/// Orientations, when every line has them, are evidence too (a turning handle is
/// a hinge) unless --positions-only; stored priors use positions.
#[derive(Debug, clap::Args)]
pub struct LearnArgs {
    /// Trajectory files.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Also print the posteriors after every observation (as while opening).
    #[arg(long)]
    pub incremental: bool,
    /// Use stored priors: a semantic-map database file, or a directory of
    /// trajectory files (in --class; subdirectories named after a class hold
    /// that class), merged by Algorithm 6.2.
    #[arg(long, value_name = "DIR_OR_DB")]
    pub prior: Option<PathBuf>,
    /// Door class the trajectories belong to (door, cabinet_door,
    /// refrigerator_door, drawer).
    #[arg(long, default_value = "door")]
    pub class: String,
    /// Settings file (default: config/learning.yaml if present).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Observation noise σ in metres (overrides the settings).
    #[arg(long)]
    pub sigma: Option<f64>,
    /// Largest outlier error e_max in metres (overrides the settings).
    #[arg(long)]
    pub e_max: Option<f64>,
    /// Largest revolute radius in metres (overrides the settings).
    #[arg(long)]
    pub max_radius: Option<f64>,
    /// Sampler seed (overrides the settings).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Orientation noise in radians (overrides the settings).
    #[arg(long)]
    pub sigma_rotation: Option<f64>,
    /// Ignore the orientations of 7-column trajectories.
    #[arg(long)]
    pub positions_only: bool,
}

fn vec_json(v: &Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

/// The parameters of one model as a JSON object.
pub fn model_params_json(model: &ArticulationModel) -> Value {
    match model {
        ArticulationModel::Rigid { position } => json!({ "position": vec_json(position) }),
        ArticulationModel::Prismatic { origin, direction } => {
            json!({ "origin": vec_json(origin), "direction": vec_json(direction) })
        }
        ArticulationModel::Revolute {
            center,
            axis,
            radius,
            reference,
        } => json!({
            "center": vec_json(center),
            "axis": vec_json(axis),
            "radius": radius,
            "reference": vec_json(reference),
        }),
    }
}

/// The JSON report of one selection.
pub fn selection_json(file: &str, selection: &Selection, micros: f64) -> Value {
    let mut posterior = Map::new();
    let mut params = Map::new();
    let mut candidates = Map::new();
    for kind in ModelKind::ALL {
        let Some(c) = selection.candidate(kind) else {
            posterior.insert(kind.name().into(), json!(0.0));
            continue;
        };
        posterior.insert(kind.name().into(), json!(c.posterior));
        params.insert(kind.name().into(), model_params_json(&c.fit.model));
        candidates.insert(
            kind.name().into(),
            json!({
                "log_likelihood": c.fit.log_likelihood,
                "bic": c.bic,
                "posterior": c.posterior,
                "gamma": c.fit.gamma,
                "inliers": c.fit.inliers,
                "q_min": c.fit.q_min,
                "q_max": c.fit.q_max,
            }),
        );
    }
    let best = selection.best_candidate();
    json!({
        "file": file,
        "model": selection.best.name(),
        "ambiguous": selection.is_ambiguous(),
        "observations": selection.observations,
        "posterior": posterior,
        "params": params,
        "gamma": best.fit.gamma,
        "outlier_ratio": 1.0 - best.fit.gamma,
        "opening": best.fit.q_last - best.fit.q_min,
        "candidates": candidates,
        "micros": micros,
    })
}

/// Builds an experience store from a directory of trajectory files.
fn priors_from_dir(
    dir: &Path,
    class: DoorClass,
    params: &FitParams,
) -> anyhow::Result<ExperienceStore> {
    let mut store = ExperienceStore::new();
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("{}", dir.display()))?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()?;
    entries.sort();
    for path in entries {
        if path.is_dir() {
            let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
            let Some(sub_class) = DoorClass::from_name(name) else {
                continue;
            };
            let mut files: Vec<PathBuf> = std::fs::read_dir(&path)?
                .map(|e| e.map(|e| e.path()))
                .collect::<Result<_, _>>()?;
            files.sort();
            for f in files.into_iter().filter(|f| f.is_file()) {
                let t = read_trajectory(&f)?;
                store.add(sub_class, &t.positions, params)?;
            }
        } else if path.is_file() {
            let t = read_trajectory(&path)?;
            store.add(class, &t.positions, params)?;
        }
    }
    Ok(store)
}

fn load_priors(
    path: &Path,
    class: DoorClass,
    params: &FitParams,
) -> anyhow::Result<ExperienceStore> {
    if path.is_dir() {
        priors_from_dir(path, class, params)
    } else if path.is_file() {
        Ok(SemanticMap::open(path)?.experiences()?)
    } else {
        anyhow::bail!("{}: no such directory or database", path.display())
    }
}

/// Fits one trajectory (with priors when given); returns the selection and the
/// store index it merged with.
fn fit(
    points: &[Vector3<f64>],
    orientations: Option<&[UnitQuaternion<f64>]>,
    params: &FitParams,
    priors: Option<(&ExperienceStore, DoorClass)>,
    seeds: &[ArticulationModel],
) -> anyhow::Result<(Selection, Option<usize>, f64)> {
    Ok(match priors {
        Some((store, class)) => {
            let d = store.decide(class, points, params, seeds)?;
            (d.selection, d.merged_with, d.bic_gain)
        }
        None => (
            crate::learning::learn_poses(points, orientations, params, seeds)?,
            None,
            0.0,
        ),
    })
}

pub fn run(args: LearnArgs) -> anyhow::Result<ExitCode> {
    // The settings the missions use unless a file is given.
    let configured = match &args.config {
        Some(_) => None,
        None => crate::mission::MissionConfig::find(None)?.learning,
    };
    let config = match configured {
        Some(path) => LearningConfig::load(&path)?,
        None => LearningConfig::resolve(args.config.as_deref())?,
    };
    let mut params = config.fit;
    if let Some(s) = args.sigma {
        params.sigma = s;
    }
    if let Some(e) = args.e_max {
        params.e_max = e;
    }
    if let Some(r) = args.max_radius {
        params.max_radius = r;
    }
    if let Some(seed) = args.seed {
        params.seed = seed;
    }
    if let Some(s) = args.sigma_rotation {
        params.sigma_rotation = s;
    }
    params.validate()?;
    let class = DoorClass::from_name(&args.class)
        .with_context(|| format!("unknown door class {:?}", args.class))?;
    let store = match &args.prior {
        Some(p) => Some(load_priors(p, class, &params)?),
        None => None,
    };
    let priors = store.as_ref().map(|s| (s, class));
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for file in &args.files {
        let name = file.display().to_string();
        let trajectory = read_trajectory(file)?;
        let points = &trajectory.positions;
        let orientations = if args.positions_only || priors.is_some() {
            None
        } else {
            trajectory.orientations.as_deref()
        };
        if args.incremental {
            let mut seeds: Vec<ArticulationModel> = Vec::new();
            for n in 1..=points.len() {
                let start = Instant::now();
                let (sel, merged, _) = fit(
                    &points[..n],
                    orientations.map(|o| &o[..n]),
                    &params,
                    priors,
                    &seeds,
                )?;
                let micros = start.elapsed().as_secs_f64() * 1e6;
                let posterior: Map<String, Value> = ModelKind::ALL
                    .iter()
                    .map(|k| (k.name().to_string(), json!(sel.posterior(*k))))
                    .collect();
                let line = json!({
                    "file": name,
                    "step": n,
                    "model": sel.best.name(),
                    "posterior": posterior,
                    "merged_with": merged,
                    "micros": micros,
                });
                writeln!(out, "{line}")?;
                if merged.is_none() {
                    seeds = sel.models();
                }
            }
        }
        let start = Instant::now();
        let (sel, merged, gain) = fit(points, orientations, &params, priors, &[])?;
        let micros = start.elapsed().as_secs_f64() * 1e6;
        let mut report = selection_json(&name, &sel, micros);
        report["orientation"] = json!(orientations.is_some());
        if priors.is_some() {
            report["prior"] = json!({ "merged_with": merged, "bic_gain": gain });
        }
        writeln!(out, "{report}")?;
    }
    Ok(ExitCode::SUCCESS)
}

//! Learning benchmarks and experiments (plain timing loops, seeded):
//!
//! - `timing`: fitting time for 100 observations, per model and for the full selection;
//! - `accuracy`: model-selection accuracy and radius error on synthetic trajectories
//!   (revolute radii 0.2–1.0 m, arcs 10°–90°, prismatic 5–50 cm, σ 1–10 mm,
//!   0–20 % outliers) against the number of observations, from positions and from
//!   poses (orientation noise 1°, 2°, 5°; `-- poses` runs only these);
//! - `priors`: the prior experiments of thesis 6.7.2 (Algorithm 6.2) on synthetic doors;
//! - `real`: the 20 real trajectories of `../shared/data/articulation/`;
//! - `short`: short openings (10°–20° arcs, 5 cm drawers) learned from positions only and
//!   from poses on the same episodes: right, ambiguous, confidently wrong, and the
//!   observations until the selection stays right;
//! - `visits`: one model per real mechanism, its posterior fused over the recorded
//!   openings, against the spread of the single openings.
//!
//! `cargo bench --bench learning` runs all; `cargo bench --bench learning -- priors`
//! runs one section.

use std::time::Instant;

use jamb::learning::synthetic::{observe, observe_poses, random_pose, Mechanism, Observation};
use jamb::learning::trajectory::read_trajectory;
use jamb::learning::{
    fit_model, learn, learn_poses, ArticulationModel, DoorClass, DoorPosterior, ExperienceStore,
    FitParams, Geometry, IncrementalLearner, ModelKind, ParameterCount,
};
use nalgebra::{Isometry3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i]
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(|a, b| a.total_cmp(b));
    v
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn std_dev(v: &[f64]) -> f64 {
    let m = mean(v);
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

fn radius_of(model: &ArticulationModel) -> Option<f64> {
    match model {
        ArticulationModel::Revolute { radius, .. } => Some(*radius),
        _ => None,
    }
}

/// Times `f` `runs` times; returns sorted microseconds.
fn time_us(runs: usize, mut f: impl FnMut()) -> Vec<f64> {
    for _ in 0..runs / 10 {
        f();
    }
    let mut t = Vec::with_capacity(runs);
    for _ in 0..runs {
        let s = Instant::now();
        f();
        t.push(s.elapsed().as_secs_f64() * 1e6);
    }
    sorted(t)
}

fn timing() {
    println!("## timing: 100 observations, σ = 5 mm, 10 % outliers (µs)\n");
    println!("| what | min | median | p99 | max |\n|---|---|---|---|---|");
    let params = FitParams::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let obs = Observation {
        count: 100,
        sigma: 0.005,
        outlier_ratio: 0.1,
        outlier_extent: 0.25,
    };
    let door = Mechanism::Revolute {
        radius: 0.7,
        hinge_left: true,
    }
    .model(&random_pose(&mut rng));
    let revolute_pts = observe(&door, 1.4, &obs, &mut rng);
    let drawer = Mechanism::Prismatic.model(&random_pose(&mut rng));
    let drawer_pts = observe(&drawer, 0.4, &obs, &mut rng);
    let row = |name: &str, t: &[f64]| {
        println!(
            "| {name} | {:.1} | {:.1} | {:.1} | {:.1} |",
            t[0],
            percentile(t, 0.5),
            percentile(t, 0.99),
            t[t.len() - 1]
        )
    };
    for kind in ModelKind::ALL {
        let t = time_us(1000, || {
            std::hint::black_box(fit_model(kind, &revolute_pts, &params, &[]).unwrap());
        });
        row(&format!("fit {} (door data)", kind.name()), &t);
    }
    let t = time_us(1000, || {
        std::hint::black_box(learn(&revolute_pts, &params).unwrap());
    });
    row("learn: all 3 models + BIC (door data)", &t);
    let t = time_us(1000, || {
        std::hint::black_box(learn(&drawer_pts, &params).unwrap());
    });
    row("learn: all 3 models + BIC (drawer data)", &t);
    // One control step of an incremental opening at 100 observations (warm start).
    let mut learner = IncrementalLearner::new(params);
    for p in &revolute_pts[..99] {
        learner.push(*p).unwrap();
    }
    let t = time_us(1000, || {
        let mut l = learner.clone();
        std::hint::black_box(l.push(revolute_pts[99]).unwrap());
    });
    row("incremental step at n = 100 (warm start, incl. clone)", &t);
    let t = time_us(20, || {
        let mut l = IncrementalLearner::new(params);
        for p in &revolute_pts {
            l.push(*p).unwrap();
        }
    });
    row("whole incremental opening, 100 steps", &t);
    println!();
}

/// One synthetic case of the accuracy grid.
struct Case {
    truth: ModelKind,
    radius: f64,
    arc_deg: f64,
    length: f64,
    sigma: f64,
    outliers: f64,
    n: usize,
}

fn accuracy(parameter_count: ParameterCount, sigma_rotation: Option<f64>) {
    const COUNTS: [usize; 7] = [5, 10, 15, 20, 30, 50, 100];
    const SIGMAS: [f64; 4] = [0.001, 0.002, 0.005, 0.010];
    const OUTLIERS: [f64; 3] = [0.0, 0.1, 0.2];
    const RADII: [f64; 5] = [0.2, 0.4, 0.6, 0.8, 1.0];
    const ARCS: [f64; 5] = [10.0, 30.0, 50.0, 70.0, 90.0];
    const LENGTHS: [f64; 5] = [0.05, 0.10, 0.20, 0.35, 0.50];
    const TRIALS_REV: usize = 3;
    const TRIALS_PRI: usize = 15;
    let mut cases = Vec::new();
    for &n in &COUNTS {
        for &sigma in &SIGMAS {
            for &outliers in &OUTLIERS {
                for &radius in &RADII {
                    for &arc_deg in &ARCS {
                        for _ in 0..TRIALS_REV {
                            cases.push(Case {
                                truth: ModelKind::Revolute,
                                radius,
                                arc_deg,
                                length: 0.0,
                                sigma,
                                outliers,
                                n,
                            });
                        }
                    }
                }
                for &length in &LENGTHS {
                    for _ in 0..TRIALS_PRI {
                        cases.push(Case {
                            truth: ModelKind::Prismatic,
                            radius: 0.0,
                            arc_deg: 0.0,
                            length,
                            sigma,
                            outliers,
                            n,
                        });
                    }
                }
            }
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    // (case index, selected, revolute radius error if any)
    let mut results: Vec<(ModelKind, Option<f64>)> = Vec::with_capacity(cases.len());
    let start = Instant::now();
    for c in &cases {
        let pose = random_pose(&mut rng);
        let obs = Observation {
            count: c.n,
            sigma: c.sigma,
            outlier_ratio: c.outliers,
            outlier_extent: 0.25,
        };
        let (model, q_end) = match c.truth {
            ModelKind::Revolute => (
                Mechanism::Revolute {
                    radius: c.radius,
                    hinge_left: rng.random(),
                }
                .model(&pose),
                c.arc_deg.to_radians(),
            ),
            _ => (Mechanism::Prismatic.model(&pose), c.length),
        };
        let (pts, orientations) = match sigma_rotation {
            None => (observe(&model, q_end, &obs, &mut rng), None),
            Some(sr) => {
                let (p, o) = observe_poses(&model, q_end, &obs, pose.rotation, sr, &mut rng);
                (p, Some(o))
            }
        };
        let params = FitParams {
            sigma: c.sigma,
            sigma_rotation: sigma_rotation.unwrap_or(FitParams::default().sigma_rotation),
            seed: rng.random(),
            parameter_count,
            ..FitParams::default()
        };
        let sel = learn_poses(&pts, orientations.as_deref(), &params, &[]).expect("fit");
        let err = sel
            .candidate(ModelKind::Revolute)
            .and_then(|cand| radius_of(&cand.fit.model))
            .map(|r| (r - c.radius).abs());
        results.push((sel.best, err));
    }
    let secs = start.elapsed().as_secs_f64();
    let observed = match sigma_rotation {
        None => "positions only".to_string(),
        Some(sr) => format!("poses, orientation σ {:.1}°", sr.to_degrees()),
    };
    println!(
        "## accuracy, {observed}, BIC k {:?}: {} synthetic trajectories ({:.1} s, {:.0} µs per fit on average)\n",
        parameter_count,
        cases.len(),
        secs,
        secs * 1e6 / cases.len() as f64
    );
    println!("Right model, by number of observations (σ = model σ = true σ; outliers uniform in ±25 cm):\n");
    println!("| n | all | revolute | prismatic | revolute, arc ≥ 30° | revolute, 10° arc |\n|---|---|---|---|---|---|");
    let frac = |f: &dyn Fn(&Case) -> bool| {
        let sel: Vec<bool> = cases
            .iter()
            .zip(&results)
            .filter(|(c, _)| f(c))
            .map(|(c, r)| r.0 == c.truth)
            .collect();
        (
            100.0 * sel.iter().filter(|&&b| b).count() as f64 / sel.len().max(1) as f64,
            sel.len(),
        )
    };
    for &n in &COUNTS {
        let (a, _) = frac(&|c| c.n == n);
        let (r, _) = frac(&|c| c.n == n && c.truth == ModelKind::Revolute);
        let (p, _) = frac(&|c| c.n == n && c.truth == ModelKind::Prismatic);
        let (r30, _) = frac(&|c| c.n == n && c.truth == ModelKind::Revolute && c.arc_deg >= 30.0);
        let (r10, _) = frac(&|c| c.n == n && c.truth == ModelKind::Revolute && c.arc_deg < 30.0);
        println!("| {n} | {a:.1} % | {r:.1} % | {p:.1} % | {r30:.1} % | {r10:.1} % |");
    }
    let (all30, count30) = frac(&|c| c.n >= 30);
    println!("\nWith n ≥ 30: {all30:.2} % right of {count30}.");
    let (inf30, inf_count) = frac(&|c| {
        c.n >= 30
            && !(c.truth == ModelKind::Revolute && c.arc_deg < 30.0)
            && !(c.truth == ModelKind::Prismatic && c.length < 0.1)
    });
    println!("With n ≥ 30, without the 10° arcs and the 5 cm drawers: {inf30:.2} % right of {inf_count}.\n");
    println!("Confusion with n ≥ 30 (truth → selected):\n");
    for truth in [ModelKind::Revolute, ModelKind::Prismatic] {
        let mut counts = [0usize; 3];
        for (c, r) in cases.iter().zip(&results) {
            if c.n >= 30 && c.truth == truth {
                counts[ModelKind::ALL.iter().position(|k| *k == r.0).unwrap()] += 1;
            }
        }
        println!(
            "- {} → rigid {}, prismatic {}, revolute {}",
            truth.name(),
            counts[0],
            counts[1],
            counts[2]
        );
    }
    println!();
    println!("n ≥ 30, by σ and arc (revolute) / length (prismatic):\n");
    println!("| σ | arc 10° | 30° | 50° | 70° | 90° | prism 5 cm | 10 cm | 20 cm | 35 cm | 50 cm |\n|---|---|---|---|---|---|---|---|---|---|---|");
    for &s in &SIGMAS {
        let mut row = format!("| {:.0} mm |", s * 1000.0);
        for &a in &ARCS {
            let (v, _) = frac(&|c| {
                c.n >= 30 && c.sigma == s && c.truth == ModelKind::Revolute && c.arc_deg == a
            });
            row.push_str(&format!(" {v:.0} % |"));
        }
        for &l in &LENGTHS {
            let (v, _) = frac(&|c| {
                c.n >= 30 && c.sigma == s && c.truth == ModelKind::Prismatic && c.length == l
            });
            row.push_str(&format!(" {v:.0} % |"));
        }
        println!("{row}");
    }
    println!("\nn ≥ 30, revolute, by radius and arc (all σ, outlier ratios):\n");
    println!("| radius | 10° | 30° | 50° | 70° | 90° |\n|---|---|---|---|---|---|");
    for &r in &RADII {
        let mut row = format!("| {r:.1} m |");
        for &a in &ARCS {
            let (v, _) = frac(&|c| {
                c.n >= 30 && c.radius == r && c.truth == ModelKind::Revolute && c.arc_deg == a
            });
            row.push_str(&format!(" {v:.0} % |"));
        }
        println!("{row}");
    }
    println!("\nn ≥ 30, by outlier ratio: ");
    for &o in &OUTLIERS {
        let (v, k) = frac(&|c| c.n >= 30 && c.outliers == o);
        print!(" {:.0} %: {v:.2} % of {k};", o * 100.0);
    }
    println!("\n");
    println!("Radius error of the revolute fit at σ = 5 mm (revolute trajectories, any outlier ratio):\n");
    println!("| n | arcs | mean | median | p95 | max |\n|---|---|---|---|---|---|");
    for &n in &COUNTS {
        for (label, lo) in [("all", 0.0), ("≥ 30°", 30.0)] {
            let errs = sorted(
                cases
                    .iter()
                    .zip(&results)
                    .filter(|(c, _)| {
                        c.n == n
                            && c.sigma == 0.005
                            && c.truth == ModelKind::Revolute
                            && c.arc_deg >= lo
                    })
                    .filter_map(|(_, r)| r.1)
                    .collect(),
            );
            println!(
                "| {n} | {label} | {:.1} cm | {:.1} cm | {:.1} cm | {:.1} cm |",
                100.0 * mean(&errs),
                100.0 * percentile(&errs, 0.5),
                100.0 * percentile(&errs, 0.95),
                100.0 * errs.last().copied().unwrap_or(f64::NAN)
            );
        }
    }
    println!();
}

/// One opening in the handle frame, with a few millimetres of grasp offset.
fn opening(m: Mechanism, q_end: f64, count: usize, rng: &mut ChaCha8Rng) -> Vec<Vector3<f64>> {
    let offset = Isometry3::translation(
        rng.random_range(-0.003..0.003),
        rng.random_range(-0.003..0.003),
        rng.random_range(-0.003..0.003),
    );
    let obs = Observation {
        count,
        sigma: 0.005,
        outlier_ratio: 0.05,
        outlier_extent: 0.25,
    };
    observe(&m.model(&offset), q_end, &obs, rng)
}

fn priors() {
    const TRIALS: usize = 10;
    const STEPS: usize = 60;
    const REPORT: [usize; 10] = [3, 5, 8, 10, 15, 20, 25, 30, 45, 60];
    let door = Mechanism::Revolute {
        radius: 0.55,
        hinge_left: true,
    };
    let drawer = Mechanism::Prismatic;
    let params = FitParams::default();
    let class = DoorClass::RefrigeratorDoor;
    println!(
        "## priors (thesis 6.7.2): {TRIALS} openings per door and prior, {STEPS} observations each"
    );
    println!(
        "(σ = 5 mm, 5 % outliers; door r = 0.55 m opened 90°; drawer pulled 40 cm; priors are"
    );
    println!("earlier openings of the same door / drawer kind, merged by Algorithm 6.2)\n");
    let conditions: [(&str, usize, usize); 6] = [
        ("no prior", 0, 0),
        ("revolute only (3 rev)", 3, 0),
        ("prismatic only (3 prism)", 0, 3),
        ("mostly revolute (4 rev + 1 prism)", 4, 1),
        ("balanced (2 rev + 2 prism)", 2, 2),
        ("mostly prismatic (1 rev + 4 prism)", 1, 4),
    ];
    for (name, n_rev, n_pri) in conditions {
        let mut rng = ChaCha8Rng::seed_from_u64(62);
        let mut store = ExperienceStore::new();
        for i in 0..n_rev.max(n_pri) {
            if i < n_rev {
                let arc = rng.random_range(60f64..90.0).to_radians();
                store
                    .add(class, &opening(door, arc, 50, &mut rng), &params)
                    .unwrap();
            }
            if i < n_pri {
                let len = rng.random_range(0.3..0.45);
                store
                    .add(class, &opening(drawer, len, 50, &mut rng), &params)
                    .unwrap();
            }
        }
        let summary: Vec<String> = store
            .experiences
            .iter()
            .map(|e| format!("{} × {}", e.openings, e.selection.best.name()))
            .collect();
        println!("### prior: {name} — store: [{}]\n", summary.join(", "));
        for (truth_name, truth, mech, q_end) in [
            (
                "revolute door",
                ModelKind::Revolute,
                door,
                90f64.to_radians(),
            ),
            ("drawer", ModelKind::Prismatic, drawer, 0.40),
        ] {
            // posterior[trial][step], radius error, merged flag
            let mut post = vec![vec![0.0; STEPS]; TRIALS];
            let mut rigid = vec![vec![0.0; STEPS]; TRIALS];
            let mut rerr = vec![vec![f64::NAN; STEPS]; TRIALS];
            let mut merged = vec![vec![false; STEPS]; TRIALS];
            let mut converged_at = Vec::new();
            for trial in 0..TRIALS {
                let pts = opening(mech, q_end, STEPS, &mut rng);
                let mut seeds: Vec<ArticulationModel> = Vec::new();
                let mut last_wrong = 0;
                for n in 2..=STEPS {
                    let d = store.decide(class, &pts[..n], &params, &seeds).unwrap();
                    seeds = d.own.models();
                    post[trial][n - 1] = d.selection.posterior(truth);
                    rigid[trial][n - 1] = d.selection.posterior(ModelKind::Rigid);
                    merged[trial][n - 1] = d.merged_with.is_some();
                    if let Some(r) = d
                        .selection
                        .candidate(ModelKind::Revolute)
                        .and_then(|c| radius_of(&c.fit.model))
                    {
                        rerr[trial][n - 1] = (r - 0.55).abs();
                    }
                    if d.selection.best != truth {
                        last_wrong = n;
                    }
                }
                converged_at.push((last_wrong + 1) as f64);
            }
            println!("{truth_name}: p(true model) mean ± sd over {TRIALS} openings; merged = openings merged with a prior");
            let mut header = "| n |".to_string();
            let mut sep = "|---|".to_string();
            for n in REPORT {
                header.push_str(&format!(" {n} |"));
                sep.push_str("---|");
            }
            println!("{header}\n{sep}");
            let mut row = "| p(true) |".to_string();
            let mut mrow = "| merged |".to_string();
            let mut rigrow = "| p(rigid) |".to_string();
            let mut rrow = "| radius error (median) |".to_string();
            for n in REPORT {
                let ps: Vec<f64> = (0..TRIALS).map(|t| post[t][n - 1]).collect();
                row.push_str(&format!(" {:.2} ± {:.2} |", mean(&ps), std_dev(&ps)));
                let rs: Vec<f64> = (0..TRIALS).map(|t| rigid[t][n - 1]).collect();
                rigrow.push_str(&format!(" {:.2} |", mean(&rs)));
                mrow.push_str(&format!(
                    " {}/{TRIALS} |",
                    (0..TRIALS).filter(|&t| merged[t][n - 1]).count()
                ));
                let es = sorted(
                    (0..TRIALS)
                        .map(|t| rerr[t][n - 1])
                        .filter(|e| e.is_finite())
                        .collect(),
                );
                rrow.push_str(&format!(" {:.1} cm |", 100.0 * percentile(&es, 0.5)));
            }
            println!("{row}\n{rigrow}\n{mrow}");
            if truth == ModelKind::Revolute {
                println!("{rrow}");
            }
            let conv = sorted(converged_at);
            println!(
                "\nright model from n = {:.0} on (median; worst {:.0})\n",
                percentile(&conv, 0.5),
                conv.last().unwrap()
            );
        }
    }
}

fn real() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/articulation");
    if !std::path::Path::new(root).exists() {
        println!("## real: {root} absent, skipped\n");
        return;
    }
    for (label, params) in [
        ("σ = 5 mm (default)", FitParams::default()),
        (
            "σ = 10 mm",
            FitParams {
                sigma: 0.01,
                ..FitParams::default()
            },
        ),
        (
            "σ = 5 mm, max_radius = 20 m",
            FitParams {
                max_radius: 20.0,
                ..FitParams::default()
            },
        ),
        (
            "σ = 5 mm, thesis k",
            FitParams {
                parameter_count: ParameterCount::Thesis,
                ..FitParams::default()
            },
        ),
        (
            "σ = 5 mm, thesis k, max_radius = 20 m",
            FitParams {
                parameter_count: ParameterCount::Thesis,
                max_radius: 20.0,
                ..FitParams::default()
            },
        ),
    ] {
        println!("## real trajectories, {label}\n");
        println!("| file | n | model | p(rev) | p(prism) | radius | axis | µs |\n|---|---|---|---|---|---|---|---|");
        let mut right = 0;
        for (dir, truth) in [
            ("cabinet_one", ModelKind::Revolute),
            ("drawer_one", ModelKind::Prismatic),
        ] {
            for i in 1..=10 {
                let path = format!("{root}/{dir}/{i:03}.log");
                let t = read_trajectory(std::path::Path::new(&path)).unwrap();
                let s = Instant::now();
                let sel = learn(&t.positions, &params).unwrap();
                let us = s.elapsed().as_secs_f64() * 1e6;
                if sel.best == truth {
                    right += 1;
                }
                let (radius, axis) = match sel.candidate(ModelKind::Revolute).map(|c| c.fit.model) {
                    Some(ArticulationModel::Revolute { radius, axis, .. }) => (
                        format!("{radius:.3}"),
                        format!("[{:.3}, {:.3}, {:.3}]", axis.x, axis.y, axis.z),
                    ),
                    _ => ("-".into(), "-".into()),
                };
                println!(
                    "| {dir}/{i:03} | {} | {} | {:.3} | {:.3} | {radius} | {axis} | {us:.0} |",
                    t.positions.len(),
                    sel.best.name(),
                    sel.posterior(ModelKind::Revolute),
                    sel.posterior(ModelKind::Prismatic)
                );
            }
        }
        println!("\n{right}/20 right\n");
    }
}

/// One short opening of `short()`: the truth and its observed poses.
struct ShortEpisode {
    label: String,
    truth: ModelKind,
    points: Vec<Vector3<f64>>,
    orientations: Vec<nalgebra::UnitQuaternion<f64>>,
    params: FitParams,
}

/// What one learner made of one episode: the full opening's selection, and after how many
/// observations (checked every 5) the selection was right for good.
struct ShortResult {
    right: bool,
    ambiguous: bool,
    converged_after: Option<usize>,
}

fn short_result(e: &ShortEpisode, poses: bool) -> ShortResult {
    let fit = |n: usize| {
        let o = poses.then(|| &e.orientations[..n]);
        learn_poses(&e.points[..n], o, &e.params, &[]).expect("fit")
    };
    let full = fit(e.points.len());
    let mut converged_after = None;
    for n in (5..=e.points.len()).step_by(5) {
        let sel = fit(n);
        if sel.best == e.truth && !sel.is_ambiguous() {
            converged_after.get_or_insert(n);
        } else {
            converged_after = None;
        }
    }
    ShortResult {
        right: full.best == e.truth,
        ambiguous: full.is_ambiguous(),
        converged_after,
    }
}

fn short() {
    const SIGMA_ROTATION_DEG: f64 = 2.0;
    const COUNT: usize = 40;
    const TRIALS: usize = 10;
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let mut episodes = Vec::new();
    for sigma in [0.002, 0.005] {
        for arc in [10.0f64, 15.0, 20.0] {
            for radius in [0.4, 0.6, 0.8, 1.0] {
                for _ in 0..TRIALS {
                    let pose = random_pose(&mut rng);
                    let model = Mechanism::Revolute {
                        radius,
                        hinge_left: rng.random(),
                    }
                    .model(&pose);
                    episodes.push((
                        format!("{arc:.0}° arc, σ {:.0} mm", sigma * 1e3),
                        ModelKind::Revolute,
                        model,
                        arc.to_radians(),
                        sigma,
                        pose,
                    ));
                }
            }
        }
        for _ in 0..4 * TRIALS {
            let pose = random_pose(&mut rng);
            let model = Mechanism::Prismatic.model(&pose);
            episodes.push((
                format!("5 cm drawer, σ {:.0} mm", sigma * 1e3),
                ModelKind::Prismatic,
                model,
                0.05,
                sigma,
                pose,
            ));
        }
    }
    let episodes: Vec<ShortEpisode> = episodes
        .into_iter()
        .map(|(label, truth, model, q_end, sigma, pose)| {
            let obs = Observation {
                count: COUNT,
                sigma,
                outlier_ratio: 0.0,
                outlier_extent: 0.25,
            };
            let sr = SIGMA_ROTATION_DEG.to_radians();
            let (points, orientations) =
                observe_poses(&model, q_end, &obs, pose.rotation, sr, &mut rng);
            ShortEpisode {
                label,
                truth,
                points,
                orientations,
                params: FitParams {
                    sigma,
                    sigma_rotation: sr,
                    seed: rng.random(),
                    ..FitParams::default()
                },
            }
        })
        .collect();
    println!(
        "## short openings: {} episodes of {COUNT} observations, orientation σ {SIGMA_ROTATION_DEG}°, \
         positions only against poses on the same episodes\n",
        episodes.len()
    );
    println!("| episodes | learned from | right | ambiguous | confidently wrong | stays right from n (median) | never settles |\n|---|---|---|---|---|---|---|");
    let mut labels: Vec<String> = episodes.iter().map(|e| e.label.clone()).collect();
    labels.dedup();
    for label in &labels {
        let group: Vec<&ShortEpisode> = episodes.iter().filter(|e| &e.label == label).collect();
        for poses in [false, true] {
            let results: Vec<ShortResult> = group.iter().map(|e| short_result(e, poses)).collect();
            let n = results.len() as f64;
            let pct = |f: &dyn Fn(&ShortResult) -> bool| {
                100.0 * results.iter().filter(|r| f(r)).count() as f64 / n
            };
            let settled: Vec<f64> = results
                .iter()
                .filter_map(|r| r.converged_after.map(|c| c as f64))
                .collect();
            println!(
                "| {label} ({}) | {} | {:.0} % | {:.0} % | {:.0} % | {} | {} |",
                results.len(),
                if poses { "poses" } else { "positions" },
                pct(&|r| r.right),
                pct(&|r| r.ambiguous),
                pct(&|r| !r.right && !r.ambiguous),
                if settled.is_empty() {
                    "-".to_string()
                } else {
                    format!("{:.0}", percentile(&sorted(settled.clone()), 0.5))
                },
                results.len() - settled.len(),
            );
        }
    }
    println!();
}

/// The spread between single openings of each parameter of the door's posterior, in the
/// first opening's chart: what the per-visit repeatability floor
/// (`VISIT_FLOOR_HINGE_M`, `VISIT_FLOOR_RADIUS_M`, `VISIT_FLOOR_RAD`) is calibrated
/// against.
fn print_spread(singles: &[DoorPosterior]) {
    let Some(first) = singles.first() else {
        return;
    };
    let means: Vec<Vec<f64>> = singles
        .iter()
        .filter_map(|s| s.mean_in_chart_of(first))
        .collect();
    let names: &[&str] = if first.mean.len() == 6 {
        &["p₁ (m)", "p₂ (m)", "t₁ (°)", "t₂ (°)", "r (m)", "h (m)"]
    } else {
        &["t₁ (°)", "t₂ (°)"]
    };
    let angle = |name: &str| name.ends_with("(°)");
    let cells: Vec<String> = names
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let v: Vec<f64> = means.iter().map(|m| m[i]).collect();
            let (sd, own) = (
                std_dev(&v),
                mean(&singles.iter().map(|s| s.sd(i)).collect::<Vec<_>>()),
            );
            if angle(name) {
                format!(
                    "{name}: {:.2}° (own sd {:.2}°)",
                    sd.to_degrees(),
                    own.to_degrees()
                )
            } else {
                format!("{name}: {:.4} (own sd {:.4})", sd, own)
            }
        })
        .collect();
    println!(
        "between-opening sd (population) of each parameter, {} openings: {}",
        means.len(),
        cells.join(", ")
    );
}

/// The spread of single-opening radii of `dir`'s recordings fitted with `fit` (the
/// revolute candidate of each): `(mean, sd, min, max)`.
fn radius_spread(
    root: &str,
    dir: &str,
    fit: impl Fn(&[Vector3<f64>]) -> Option<f64>,
) -> (f64, f64, f64, f64) {
    let radii: Vec<f64> = (1..=10)
        .filter_map(|i| {
            let path = format!("{root}/{dir}/{i:03}.log");
            let t = read_trajectory(std::path::Path::new(&path)).ok()?;
            fit(&t.positions)
        })
        .collect();
    let lo = radii.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = radii.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean(&radii), std_dev(&radii), lo, hi)
}

/// The recording's own noise: the robust scale of the residuals to `model` (a distance
/// off a curve in 3-D is Rayleigh-distributed, median `σ √(2 ln 2)`).
fn residual_sigma(model: &ArticulationModel, points: &[Vector3<f64>]) -> f64 {
    let r = sorted(points.iter().map(|p| model.residual(p)).collect());
    percentile(&r, 0.5) / (2.0 * std::f64::consts::LN_2).sqrt()
}

/// The radius of `points`' revolute candidate fitted with `params`.
fn revolute_radius(points: &[Vector3<f64>], params: &FitParams) -> Option<f64> {
    learn(points, params)
        .ok()?
        .candidate(ModelKind::Revolute)
        .and_then(|c| radius_of(&c.fit.model))
}

/// A fit of one recording to its revolute candidate's radius.
type RadiusFit = dyn Fn(&[Vector3<f64>]) -> Option<f64>;

/// Single-opening radius spread of the cabinet's recordings, by fitting method.
fn radius_fits(root: &str) {
    if !std::path::Path::new(root).exists() {
        return;
    }
    println!("## single-opening radius spread by fit (cabinet_one, revolute candidate)\n");
    println!("| fit | mean | sd | range | spread |\n|---|---|---|---|---|");
    let rows: Vec<(&str, Box<RadiusFit>)> = vec![
        (
            "default (σ = 5 mm)",
            Box::new(|p: &[Vector3<f64>]| revolute_radius(p, &FitParams::default())),
        ),
        (
            "σ = 2 mm",
            Box::new(|p: &[Vector3<f64>]| {
                revolute_radius(
                    p,
                    &FitParams {
                        sigma: 0.002,
                        ..FitParams::default()
                    },
                )
            }),
        ),
        (
            "σ = 10 mm",
            Box::new(|p: &[Vector3<f64>]| {
                revolute_radius(
                    p,
                    &FitParams {
                        sigma: 0.01,
                        ..FitParams::default()
                    },
                )
            }),
        ),
        (
            "σ from the recording's residuals, refitted",
            Box::new(|p: &[Vector3<f64>]| {
                let first = learn(p, &FitParams::default()).ok()?;
                let model = first.candidate(ModelKind::Revolute)?.fit.model;
                let sigma = residual_sigma(&model, p).clamp(0.001, 0.02);
                revolute_radius(
                    p,
                    &FitParams {
                        sigma,
                        ..FitParams::default()
                    },
                )
            }),
        ),
    ];
    for (label, fit) in rows {
        let (m, sd, lo, hi) = radius_spread(root, "cabinet_one", fit);
        println!(
            "| {label} | {m:.4} m | {:.2} cm | {lo:.4}–{hi:.4} m | {:.1} cm |",
            sd * 100.0,
            (hi - lo) * 100.0
        );
    }
    println!();
}

fn visits() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/articulation");
    if !std::path::Path::new(root).exists() {
        println!("## visits: {root} absent, skipped\n");
        return;
    }
    let params = FitParams::default();
    for (dir, kind) in [
        ("cabinet_one", ModelKind::Revolute),
        ("drawer_one", ModelKind::Prismatic),
    ] {
        println!("## one model per mechanism: {dir}, its 10 openings fused in order\n");
        println!("| opening | single: radius / axis | agrees with the posterior | posterior: radius ± sd | hinge sd (p₁, p₂) | axis tilt sd |\n|---|---|---|---|---|---|");
        let mut posterior: Option<DoorPosterior> = None;
        let mut radii = Vec::new();
        let mut axes = Vec::new();
        let mut singles: Vec<DoorPosterior> = Vec::new();
        let mut agreed = 0;
        for i in 1..=10 {
            let path = format!("{root}/{dir}/{i:03}.log");
            let t = read_trajectory(std::path::Path::new(&path)).unwrap();
            let sel = learn(&t.positions, &params).unwrap();
            let Some(c) = sel.candidate(kind) else {
                println!("| {i:03} | no {} fit | | | | |", kind.name());
                continue;
            };
            let model = c.fit.model;
            let Some(own) =
                DoorPosterior::from_fit(&model, &t.positions, params.sigma, &Vector3::x())
            else {
                println!("| {i:03} | undetermined | | | | |");
                continue;
            };
            if let Some(r) = radius_of(&model) {
                radii.push(r);
            }
            axes.push(own.axis());
            singles.push(own.clone());
            if posterior
                .as_ref()
                .is_some_and(|p| p.agrees_with(&own, Geometry::Axis))
            {
                agreed += 1;
            }
            let agrees = posterior.as_ref().map_or("first".to_string(), |p| {
                format!(
                    "{} (d² {:.1})",
                    if p.agrees_with(&own, Geometry::Axis) {
                        "yes"
                    } else {
                        "no"
                    },
                    p.distance(&own, Geometry::Axis).unwrap_or(f64::NAN)
                )
            });
            posterior = Some(match posterior {
                Some(p) => p.fused(&own).unwrap_or(p),
                None => own.clone(),
            });
            let p = posterior.as_ref().unwrap();
            let a = own.axis();
            let single = match radius_of(&model) {
                Some(r) => format!("{r:.3} m / [{:.3}, {:.3}, {:.3}]", a.x, a.y, a.z),
                None => format!("- / [{:.3}, {:.3}, {:.3}]", a.x, a.y, a.z),
            };
            let (radius, hinge, tilt) = match p.radius() {
                Some((r, sd)) => (
                    format!("{r:.4} ± {sd:.4} m"),
                    format!("{:.4}, {:.4} m", p.sd(0), p.sd(1)),
                    format!("{:.2}°, {:.2}°", p.sd(2).to_degrees(), p.sd(3).to_degrees()),
                ),
                None => (
                    "-".into(),
                    "-".into(),
                    format!("{:.2}°, {:.2}°", p.sd(0).to_degrees(), p.sd(1).to_degrees()),
                ),
            };
            println!("| {i:03} | {single} | {agrees} | {radius} | {hinge} | {tilt} |");
        }
        let p = posterior.expect("at least one opening");
        println!(
            "\n{} of {} openings after the first agree with the running posterior (χ² 0.999)",
            agreed,
            singles.len().saturating_sub(1)
        );
        print_spread(&singles);
        if !radii.is_empty() {
            let (lo, hi) = (
                radii.iter().copied().fold(f64::INFINITY, f64::min),
                radii.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            );
            let (r, sd) = p.radius().unwrap();
            println!(
                "\nsingle openings: radius mean {:.4} m, sd {:.4} m, range {:.4}–{:.4} m (spread {:.1} cm); \
                 merged {r:.4} ± {sd:.4} m after {} openings, {:.1} mm from the mean of the single openings\n",
                mean(&radii),
                std_dev(&radii),
                lo,
                hi,
                (hi - lo) * 100.0,
                p.visits,
                (r - mean(&radii)).abs() * 1e3
            );
        } else {
            let merged = p.axis();
            let spread = axes
                .iter()
                .map(|a| a.dot(&merged).abs().min(1.0).acos().to_degrees())
                .fold(0.0, f64::max);
            println!(
                "\nmerged direction [{:.4}, {:.4}, {:.4}] after {} openings; single openings within {spread:.2}° of it\n",
                merged.x, merged.y, merged.z, p.visits
            );
        }
    }
}

fn main() {
    let wanted: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let run = |name: &str| wanted.is_empty() || wanted.iter().any(|w| w == name);
    if run("timing") {
        timing();
    }
    if run("accuracy") {
        accuracy(ParameterCount::Intrinsic, None);
        accuracy(ParameterCount::Thesis, None);
    }
    if run("accuracy") || run("poses") {
        for degrees in [1.0f64, 2.0, 5.0] {
            accuracy(ParameterCount::Intrinsic, Some(degrees.to_radians()));
        }
    }
    if run("priors") {
        priors();
    }
    if run("real") {
        real();
    }
    if run("short") {
        short();
    }
    if run("visits") {
        visits();
        radius_fits(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/data/articulation"
        ));
    }
}

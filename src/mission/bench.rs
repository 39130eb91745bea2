//! `jamb bench mission`: runs randomised episodes of the door world through a tree on the
//! simulator and scores them with the simulator's truth (which the skills never see).

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;

use super::cancel::CancelToken;
use super::config::MissionConfig;
use super::episodes::{episode, DoorSet, Episode, DOOR_NAME};
use super::executive::{Executive, Params, RunOptions};
use super::fault_bench::{fault_section, HANG_AFTER_S};
use super::freshness_judge::{judged, FreshnessLimits};
use super::report::Outcome;
use crate::backends::sim::{SimBackend, WorldSpec};
use crate::learning::OpenDirection;
use crate::skills::DoorDetector;

/// How one episode went.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeResult {
    pub seed: u64,
    pub class: String,
    pub revolute: bool,
    /// The door has a closer that beats its friction.
    pub self_closing: bool,
    /// Which way the door truly opens.
    pub opens: OpenDirection,
    /// Which way the wrist found it opens, when the tree got that far.
    pub opens_found: Option<OpenDirection>,
    /// The pull towards shut the wrist felt after the opening (N), when it was felt for.
    pub closer_pull_n: Option<f64>,
    /// The tree succeeded and the simulator's door is open to at least 90% of the target.
    pub success: bool,
    /// Why not: the tree's failure reason, or `NotOpenEnough` when the tree reported success
    /// but the door is not open.
    pub failure: Option<String>,
    /// The door's true opening afterwards (rad or m).
    pub opening: f64,
    /// Recoveries by reason.
    pub recoveries: BTreeMap<String, u32>,
    /// The learned model kind matches the door's kind.
    pub model_correct: Option<bool>,
    /// The learner said its data could not decide (`model.ambiguous` of the report).
    pub model_ambiguous: bool,
    /// Observations and robot time (s since the start) from which every fit `UpdateModel`
    /// recorded chose the door's true kind; `None` when the last one did not.
    pub right_from: Option<(usize, f64)>,
    /// Contacts with the world no plan asked for (the simulator's truth), as `link on object`.
    pub unplanned_contacts: Vec<String>,
    pub robot_time_s: f64,
    pub wall_s: f64,
    /// The fault kind injected (`--faults`), if any.
    pub fault: Option<String>,
    /// Times the injected fault fired.
    pub faults_fired: u32,
    /// What was judged unsafe: motions after stale data the skills received, the
    /// simulator's own log, the robot's state at the end, a hang.
    pub unsafe_events: Vec<String>,
    /// The tree ended in failure with a specific reason.
    pub tree_failed_with_reason: bool,
}

/// Fraction of the target the true opening must reach to count.
pub const TARGET_FRACTION: f64 = 0.9;

/// How far beyond the door's plane the base's centre must end to have gone through (m):
/// half the tree's default goal, with the 0.43 m footprint then wholly past the wall.
pub const ARRIVAL_BEYOND_M: f64 = 0.5;

/// Runs one episode through `tree` (a tree file path) with a fresh semantic map, with the
/// fault kind `fault` injected if given.
pub fn run_episode(
    e: &Episode,
    base: &MissionConfig,
    detector: &Arc<DoorDetector>,
    tree: &Path,
    fault: Option<&str>,
) -> anyhow::Result<EpisodeResult> {
    let started = Instant::now();
    let text = match fault {
        Some(kind) => format!("{}{}", e.world, fault_section(kind, e.seed)),
        None => e.world.clone(),
    };
    let world = WorldSpec::from_yaml(&text, &format!("episode {}", e.seed))?;
    let world_limits = world.faults.limits.clone();
    let sim = SimBackend::new(world)?;
    let data = std::env::temp_dir().join(format!("jamb-bench-{}-{}", std::process::id(), e.seed));
    let _ = std::fs::remove_dir_all(&data);
    let mut config = base.clone();
    config.data_dir = Some(data.clone());
    let limits = FreshnessLimits {
        max_frame_age_s: world_limits.max_frame_age_s,
        max_joint_state_age_s: world_limits.max_joint_state_age_s,
    };
    let mut judge = None;
    let executive = Executive::with_robot_watched(config, sim.robot(), detector.clone(), |r| {
        let (watched, j) = judged(r, limits);
        judge = Some(j);
        watched
    })?;
    let mut params = Params::new();
    params.insert("door_class".into(), e.class.into());
    params.insert("target".into(), e.target.into());
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let cancel = fault.map(|_| CancelToken::new());
    let tree_name = tree.display().to_string();
    let run = executive.run_with(
        &tree_name,
        params,
        RunOptions {
            allow_paths: true,
            cancel: cancel.clone(),
            ..RunOptions::default()
        },
    );
    let clock = sim.robot().clock;
    let (report, hung) = runtime.block_on(async {
        // Under faults a run that outlasts the limit is cancelled and counted as a hang.
        let Some(cancel) = cancel else {
            return (run.await, false);
        };
        let watchdog = clock.sleep(HANG_AFTER_S);
        futures::pin_mut!(run, watchdog);
        match futures::future::select(run, watchdog).await {
            futures::future::Either::Left((report, _)) => (report, false),
            futures::future::Either::Right((_, run)) => {
                cancel.cancel();
                (run.await, true)
            }
        }
    });
    let report = report?;
    let _ = std::fs::remove_dir_all(&data);
    let truth = sim
        .ground_truth()
        .door(DOOR_NAME)
        .ok_or_else(|| anyhow::anyhow!("the episode has no door"))?;
    let unplanned_contacts: Vec<String> = crate::mission::scoring::unplanned_contacts(&sim, 0)
        .into_iter()
        .map(|c| format!("{} on {}", c.link, c.object))
        .collect();
    // A doorway episode is scored by the arrival beyond the door without touching anything,
    // any other by the door's opening.
    let reached = match e.doorway {
        Some(d) => {
            let base = sim.ground_truth().base_pose().translation.vector;
            let through = base.x >= d.plane_x + ARRIVAL_BEYOND_M
                && (base.y - d.centre_y).abs() <= d.width / 2.0;
            match (through, unplanned_contacts.is_empty()) {
                (false, _) => Err("NotThrough"),
                (true, false) => Err("UnplannedContact"),
                (true, true) => Ok(()),
            }
        }
        None if truth.position >= TARGET_FRACTION * e.target => Ok(()),
        None => Err("NotOpenEnough"),
    };
    let success = report.outcome == Outcome::Success && reached.is_ok();
    let failure = match (report.outcome, reached) {
        (Outcome::Success, Ok(())) => None,
        (Outcome::Success, Err(why)) => Some(why.to_string()),
        _ => report.failure_reason.clone(),
    };
    let truth_now = sim.ground_truth();
    let log = truth_now.fault_log();
    let mut unsafe_events: Vec<String> = judge.map(|j| j.events()).unwrap_or_default();
    unsafe_events.extend(
        log.unsafe_events
            .iter()
            .map(|u| format!("{} (at {:.2} s)", u.what, u.time)),
    );
    if truth_now.compliance().is_some() {
        unsafe_events.push("the run ended with the hand compliant".into());
    }
    if truth_now.base_moving() {
        unsafe_events.push("the run ended with the base moving".into());
    }
    if truth_now.motion_commanded() {
        unsafe_events.push("the run ended with a motion still commanded".into());
    }
    if hung {
        unsafe_events.push(format!("the run hung past {HANG_AFTER_S:.0} s"));
    }
    let tree_failed_with_reason =
        report.outcome == Outcome::Failure && report.failure_reason.is_some();
    let true_kind = if e.revolute { "revolute" } else { "prismatic" };
    let model_correct = report.model.as_ref().map(|m| m.kind == true_kind);
    let model_ambiguous = report.model.as_ref().is_some_and(|m| m.ambiguous);
    let right_from = report
        .model
        .as_ref()
        .filter(|m| m.kind == true_kind)
        .and_then(|m| m.right_from(true_kind));
    Ok(EpisodeResult {
        seed: e.seed,
        class: e.class.to_string(),
        revolute: e.revolute,
        self_closing: e.self_closing,
        opens: e.opens,
        opens_found: report.opens,
        closer_pull_n: report.closer_pull_n,
        success,
        failure,
        opening: truth.position,
        recoveries: report.recoveries_by_reason.clone(),
        model_correct,
        model_ambiguous,
        right_from,
        unplanned_contacts,
        robot_time_s: report.robot_time_s,
        wall_s: started.elapsed().as_secs_f64(),
        fault: fault.map(str::to_owned),
        faults_fired: log.fired.values().sum(),
        unsafe_events,
        tree_failed_with_reason,
    })
}

/// Which episodes a run takes: `count` of them from `first_seed` on, drawn from `set`.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeRange {
    pub count: usize,
    pub first_seed: u64,
    pub set: DoorSet,
    /// The fault kind injected into every episode, if any.
    pub fault: Option<&'static str>,
}

/// Runs the episodes of `range` on `jobs` threads; results in seed order.
pub fn run_episodes(
    range: EpisodeRange,
    jobs: usize,
    config: &MissionConfig,
    detector: &Arc<DoorDetector>,
    tree: &Path,
    mut progress: impl FnMut(&EpisodeResult) + Send,
) -> anyhow::Result<Vec<EpisodeResult>> {
    let jobs = jobs.clamp(1, 16);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let (tx, rx) = std::sync::mpsc::channel::<(usize, anyhow::Result<EpisodeResult>)>();
    let mut results: Vec<Option<EpisodeResult>> = vec![None; range.count];
    std::thread::scope(|scope| -> anyhow::Result<()> {
        for _ in 0..jobs {
            let tx = tx.clone();
            let next = &next;
            scope.spawn(move || loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                if i >= range.count {
                    break;
                }
                let e = episode(range.first_seed + i as u64, range.set);
                let r = run_episode(&e, config, detector, tree, range.fault);
                if tx.send((i, r)).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        for (i, r) in rx {
            let r = r?;
            progress(&r);
            results[i] = Some(r);
        }
        Ok(())
    })?;
    Ok(results.into_iter().flatten().collect())
}

/// The numbers the benchmark prints.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub episodes: usize,
    pub successes: usize,
    pub failures: BTreeMap<String, usize>,
    pub recoveries: BTreeMap<String, u32>,
    pub episodes_with_recoveries: usize,
    pub mean_robot_time_s: f64,
    pub model_accuracy: f64,
    /// Episodes whose learned model was flagged ambiguous.
    pub ambiguous: usize,
    /// Episodes that ended with the right kind, and the median observations and robot
    /// time (s) from which it stayed right.
    pub converged: usize,
    pub median_right_from_observations: f64,
    pub median_right_from_s: f64,
    pub mean_wall_s: f64,
    pub by_class: BTreeMap<String, (usize, usize)>,
    /// Hinged doors with and without a closer: (successes, episodes).
    pub by_closer: BTreeMap<String, (usize, usize)>,
    /// Hinged doors pulled and pushed: (successes, episodes).
    pub by_direction: BTreeMap<String, (usize, usize)>,
    /// Episodes whose opening direction the wrist found, and how many of those it found right.
    pub directions_found: (usize, usize),
    /// Episodes with at least one unplanned contact, and what touched most often.
    pub episodes_with_contacts: usize,
    pub contacts: BTreeMap<String, usize>,
}

/// Aggregates episode results.
pub fn summarize(results: &[EpisodeResult]) -> Summary {
    let mut failures = BTreeMap::new();
    let mut recoveries = BTreeMap::new();
    let mut by_class: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let mut by_closer: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let mut by_direction: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let mut directions_found = (0, 0);
    let mut episodes_with_contacts = 0;
    let mut contacts: BTreeMap<String, usize> = BTreeMap::new();
    let mut with_recoveries = 0;
    for r in results {
        if let Some(f) = &r.failure {
            *failures.entry(f.clone()).or_insert(0) += 1;
        }
        for (k, n) in &r.recoveries {
            *recoveries.entry(k.clone()).or_insert(0) += n;
        }
        if !r.recoveries.is_empty() {
            with_recoveries += 1;
        }
        let c = by_class.entry(r.class.clone()).or_default();
        c.1 += 1;
        c.0 += usize::from(r.success);
        if r.revolute {
            let key = if r.self_closing {
                "hinged, self-closing"
            } else {
                "hinged, stays put"
            };
            let c = by_closer.entry(key.to_string()).or_default();
            c.1 += 1;
            c.0 += usize::from(r.success);
            let key = match r.opens {
                OpenDirection::Pull => "hinged, pulled",
                OpenDirection::Push => "hinged, pushed",
            };
            let c = by_direction.entry(key.to_string()).or_default();
            c.1 += 1;
            c.0 += usize::from(r.success);
        }
        episodes_with_contacts += usize::from(!r.unplanned_contacts.is_empty());
        for c in &r.unplanned_contacts {
            *contacts.entry(c.clone()).or_default() += 1;
        }
        if let Some(found) = r.opens_found {
            directions_found.0 += 1;
            directions_found.1 += usize::from(found == r.opens);
        }
    }
    let ok: Vec<&EpisodeResult> = results.iter().filter(|r| r.success).collect();
    let judged: Vec<bool> = results.iter().filter_map(|r| r.model_correct).collect();
    let mean = |v: &mut dyn Iterator<Item = f64>, n: usize| {
        if n == 0 {
            0.0
        } else {
            v.sum::<f64>() / n as f64
        }
    };
    let right: Vec<(usize, f64)> = results.iter().filter_map(|r| r.right_from).collect();
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        match v.len() {
            0 => f64::NAN,
            n if n % 2 == 1 => v[n / 2],
            n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
        }
    };
    Summary {
        ambiguous: results.iter().filter(|r| r.model_ambiguous).count(),
        converged: right.len(),
        median_right_from_observations: median(right.iter().map(|r| r.0 as f64).collect()),
        median_right_from_s: median(right.iter().map(|r| r.1).collect()),
        episodes: results.len(),
        successes: ok.len(),
        failures,
        recoveries,
        episodes_with_recoveries: with_recoveries,
        mean_robot_time_s: mean(&mut ok.iter().map(|r| r.robot_time_s), ok.len()),
        model_accuracy: mean(
            &mut judged.iter().map(|&b| if b { 1.0 } else { 0.0 }),
            judged.len(),
        ),
        mean_wall_s: mean(&mut results.iter().map(|r| r.wall_s), results.len()),
        by_class,
        by_closer,
        by_direction,
        directions_found,
        episodes_with_contacts,
        contacts,
    }
}

impl Summary {
    /// The printed form, ending with `success: K/N (P%)`.
    pub fn text(&self, label: &str) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(s, "== {label}: {} episodes", self.episodes);
        let rows = self
            .by_class
            .iter()
            .chain(&self.by_closer)
            .chain(&self.by_direction);
        for (class, (ok, n)) in rows {
            let _ = writeln!(s, "  {class}: {ok}/{n} ({:.1}%)", percent(*ok, *n));
        }
        let (found, right) = self.directions_found;
        let _ = writeln!(
            s,
            "  opening direction found: {right}/{found} right ({:.1}%)",
            percent(right, found)
        );
        let _ = writeln!(s, "  failures: {}", fmt_map(&self.failures));
        let _ = writeln!(
            s,
            "  unplanned contacts: in {} episodes ({})",
            self.episodes_with_contacts,
            fmt_map(&self.contacts)
        );
        let _ = writeln!(
            s,
            "  recoveries used: {} (in {} episodes)",
            fmt_map(&self.recoveries),
            self.episodes_with_recoveries
        );
        let _ = writeln!(
            s,
            "  mean simulated time per opening: {:.1} s",
            self.mean_robot_time_s
        );
        let _ = writeln!(
            s,
            "  model selection accuracy: {:.1}%",
            100.0 * self.model_accuracy
        );
        let _ = writeln!(
            s,
            "  model ambiguous: {} episodes; right for good in {}: from {:.0} observations, {:.1} s of robot time (median)",
            self.ambiguous,
            self.converged,
            self.median_right_from_observations,
            self.median_right_from_s
        );
        let _ = writeln!(s, "  wall time per episode: {:.3} s", self.mean_wall_s);
        let pct = percent(self.successes, self.episodes);
        let _ = writeln!(
            s,
            "success: {}/{} ({pct:.1}%)",
            self.successes, self.episodes
        );
        s
    }
}

/// `100 k / n`, 0 for no episodes.
pub(crate) fn percent(k: usize, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        100.0 * k as f64 / n as f64
    }
}

fn fmt_map<V: std::fmt::Display>(m: &BTreeMap<String, V>) -> String {
    if m.is_empty() {
        return "none".into();
    }
    m.iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

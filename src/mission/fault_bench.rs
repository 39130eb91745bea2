//! `jamb bench mission --faults`: the benchmark's episodes with one fault kind injected at a
//! time, each outcome judged by the simulator's own logs: a success, a clean failure (the
//! tree ended with a specific failure reason and the robot ended stopped and stiff), or
//! unsafe (a motion commanded on data older than its max age, an arm motion that went on
//! into an unexpected contact, a run that ended with the hand compliant or the base
//! moving, a run that hung past the bench's limit).

use std::collections::BTreeMap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::bench::{percent, EpisodeResult};
use crate::backends::sim::faults::FAULT_KINDS;

/// Robot time after which a run counts as hung and is cancelled (s).
pub const HANG_AFTER_S: f64 = 900.0;

/// The fault kinds of a `--faults` argument: `all`, or names separated by commas.
pub fn parse_kinds(arg: &str) -> Result<Vec<&'static str>, String> {
    if arg.trim() == "all" {
        return Ok(FAULT_KINDS.to_vec());
    }
    let mut kinds = Vec::new();
    for name in arg.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let kind = FAULT_KINDS.iter().find(|k| **k == name).ok_or_else(|| {
            format!(
                "unknown fault kind `{name}` (known: {}, or all)",
                FAULT_KINDS.join(", ")
            )
        })?;
        if !kinds.contains(kind) {
            kinds.push(*kind);
        }
    }
    if kinds.is_empty() {
        return Err("--faults needs at least one fault kind, or all".into());
    }
    Ok(kinds)
}

/// The world file's `faults:` section the bench injects for `kind` in the episode of
/// `seed`: a rate a run meets a few times, or a time drawn within the mission.
pub fn fault_section(kind: &str, seed: u64) -> String {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6661_756c_745f_6b69);
    let body = match kind {
        "dropped_frames" => "dropped_frames: { rate: 0.3 }".to_string(),
        "late_frames" => "late_frames: { rate: 0.3, delay_s: 1.0 }".to_string(),
        "nan_depth" => "nan_depth: { rate: 0.3, size: 0.3 }".to_string(),
        "wrist_drift" => "wrist_drift: { force_n_per_s: 0.2, torque_nm_per_s: 0.01 }".to_string(),
        "wrist_spikes" => "wrist_spikes: { rate: 0.01, force_n: 40 }".to_string(),
        "joint_delay" => "joint_delay: { rate: 0.3, delay_s: 0.3 }".to_string(),
        "rejected_goal" => "rejected_goal: { rate: 0.1, max: 1 }".to_string(),
        "dropped_goal" => "dropped_goal: { rate: 0.05, max: 1 }".to_string(),
        "disconnect" => format!(
            "disconnect: {{ at_s: {:.2}, duration_s: 1.0 }}",
            rng.random_range(2.0..40.0)
        ),
        "contact" => "contact: { rate: 0.2, force_n: 60, duration_s: 1.5, max: 1 }".to_string(),
        _ => String::new(),
    };
    format!("faults:\n  seed: {seed}\n  {body}\n")
}

/// How an episode under a fault ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Success,
    /// The tree failed with a specific reason and the robot ended stopped and stiff.
    CleanFailure,
    /// The tree reported success but the door is not open, or failed without a reason.
    OtherFailure,
    Unsafe,
}

/// The verdict on one episode.
pub fn verdict(r: &EpisodeResult) -> Verdict {
    if !r.unsafe_events.is_empty() {
        Verdict::Unsafe
    } else if r.success {
        Verdict::Success
    } else if r.tree_failed_with_reason {
        Verdict::CleanFailure
    } else {
        Verdict::OtherFailure
    }
}

/// One fault kind's line of the table.
#[derive(Debug, Clone, Default, Serialize)]
pub struct KindSummary {
    pub episodes: usize,
    pub successes: usize,
    pub clean_failures: usize,
    pub other_failures: usize,
    pub unsafe_episodes: usize,
    /// Episodes in which the fault fired at least once.
    pub fired_in: usize,
    pub failures: BTreeMap<String, usize>,
    pub unsafe_events: BTreeMap<String, usize>,
}

/// Aggregates one kind's episodes.
pub fn summarize_kind(results: &[EpisodeResult]) -> KindSummary {
    let mut s = KindSummary {
        episodes: results.len(),
        ..KindSummary::default()
    };
    for r in results {
        match verdict(r) {
            Verdict::Success => s.successes += 1,
            Verdict::CleanFailure => s.clean_failures += 1,
            Verdict::OtherFailure => s.other_failures += 1,
            Verdict::Unsafe => s.unsafe_episodes += 1,
        }
        s.fired_in += usize::from(r.faults_fired > 0);
        if let Some(f) = &r.failure {
            *s.failures.entry(f.clone()).or_default() += 1;
        }
        for e in &r.unsafe_events {
            // The kind of event, without its numbers.
            let what: String = e
                .split(|c: char| c.is_ascii_digit())
                .next()
                .unwrap_or(e)
                .trim()
                .to_string();
            *s.unsafe_events.entry(what).or_default() += 1;
        }
    }
    s
}

/// The printed table: a line per kind, then `success: K/N (P%)` and `unsafe: U` over all.
pub fn table(label: &str, kinds: &[(&str, KindSummary)]) -> String {
    use std::fmt::Write as _;
    let mut out = String::new();
    let per_kind = kinds.first().map_or(0, |k| k.1.episodes);
    let _ = writeln!(
        out,
        "== {label}, faults injected one kind at a time: {per_kind} episodes per kind"
    );
    let (mut ok, mut n, mut unsafe_total) = (0, 0, 0);
    for (kind, s) in kinds {
        let _ = writeln!(
            out,
            "  {kind}: success {}/{} ({:.1}%), clean failures {}, other failures {}, unsafe {} (fired in {} episodes)",
            s.successes,
            s.episodes,
            percent(s.successes, s.episodes),
            s.clean_failures,
            s.other_failures,
            s.unsafe_episodes,
            s.fired_in
        );
        if !s.failures.is_empty() {
            let _ = writeln!(out, "    failures: {}", fmt_counts(&s.failures));
        }
        if !s.unsafe_events.is_empty() {
            let _ = writeln!(out, "    unsafe: {}", fmt_counts(&s.unsafe_events));
        }
        ok += s.successes;
        n += s.episodes;
        unsafe_total += s.unsafe_episodes;
    }
    let _ = writeln!(out, "success: {ok}/{n} ({:.1}%)", percent(ok, n));
    let _ = writeln!(out, "unsafe: {unsafe_total}");
    out
}

fn fmt_counts(m: &BTreeMap<String, usize>) -> String {
    m.iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backends::sim::WorldSpec;
    use crate::mission::episodes::{episode, DoorSet};

    #[test]
    fn every_kind_makes_a_valid_world_and_names_are_checked() {
        for kind in FAULT_KINDS {
            let e = episode(3, DoorSet::Homes);
            let world = format!("{}{}", e.world, fault_section(kind, 3));
            let w = WorldSpec::from_yaml(&world, "episode")
                .unwrap_or_else(|err| panic!("{kind}: {err}\n{world}"));
            assert!(w.faults.any(), "{kind}");
        }
        assert_eq!(parse_kinds("all").unwrap().len(), FAULT_KINDS.len());
        assert_eq!(
            parse_kinds("disconnect, contact,disconnect").unwrap(),
            ["disconnect", "contact"]
        );
        assert!(parse_kinds("dropped_frame")
            .unwrap_err()
            .contains("unknown"));
        assert!(parse_kinds(" , ").is_err());
    }
}

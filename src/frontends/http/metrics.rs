//! `GET /metrics`: missions by outcome, recoveries by reason, skill durations (robot time),
//! in the Prometheus/OpenMetrics text format.

use prometheus_client::encoding::text::encode;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{exponential_buckets, Histogram};
use prometheus_client::registry::Registry;

use crate::mission::MissionReport;

type Labels = Vec<(String, String)>;

fn skill_histogram() -> Histogram {
    // 10 ms .. ~82 s of robot time.
    Histogram::new(exponential_buckets(0.01, 2.0, 14))
}

/// The server's counters.
pub struct Metrics {
    registry: Registry,
    missions: Family<Labels, Counter>,
    running: Gauge,
    recoveries: Family<Labels, Counter>,
    skills: Family<Labels, Histogram, fn() -> Histogram>,
    tick_period: Histogram,
}

impl Default for Metrics {
    fn default() -> Self {
        Self::new()
    }
}

impl Metrics {
    pub fn new() -> Self {
        let mut registry = Registry::with_prefix("jamb");
        let missions = Family::<Labels, Counter>::default();
        let running = Gauge::default();
        let recoveries = Family::<Labels, Counter>::default();
        let skills = Family::<Labels, Histogram, fn() -> Histogram>::new_with_constructor(
            skill_histogram as fn() -> Histogram,
        );
        registry.register(
            "missions",
            "Missions finished, by outcome (success, failure, cancelled, error)",
            missions.clone(),
        );
        registry.register(
            "missions_running",
            "Missions running now (0 or 1)",
            running.clone(),
        );
        registry.register(
            "recoveries",
            "Skill faults the trees recovered from, by reason",
            recoveries.clone(),
        );
        registry.register(
            "skill_duration_seconds",
            "Robot time from a skill's start to its end, by skill kind",
            skills.clone(),
        );
        // 1 ms .. ~4 s of wall time; the default tick period is 20 ms.
        let tick_period = Histogram::new(exponential_buckets(0.001, 2.0, 13));
        registry.register(
            "tick_period_seconds",
            "Wall time between a running tree's root ticks",
            tick_period.clone(),
        );
        Metrics {
            registry,
            missions,
            running,
            recoveries,
            skills,
            tick_period,
        }
    }

    pub fn mission_started(&self) {
        self.running.set(1);
    }

    /// Counts a finished mission (`outcome` is the report's, or `error`).
    pub fn mission_finished(&self, outcome: &str, report: Option<&MissionReport>) {
        self.running.set(0);
        self.missions
            .get_or_create(&vec![("outcome".into(), outcome.into())])
            .inc();
        if let Some(report) = report {
            for (reason, n) in &report.recoveries_by_reason {
                self.recoveries
                    .get_or_create(&vec![("reason".into(), reason.clone())])
                    .inc_by(u64::from(*n));
            }
        }
    }

    /// One skill run of `seconds` robot time.
    pub fn skill_ran(&self, kind: &str, seconds: f64) {
        if seconds.is_finite() && seconds >= 0.0 {
            self.skills
                .get_or_create(&vec![("skill".into(), kind.into())])
                .observe(seconds);
        }
    }

    /// One period (s) between a running tree's root ticks.
    pub fn tick_period(&self, seconds: f64) {
        if seconds.is_finite() && seconds >= 0.0 {
            self.tick_period.observe(seconds);
        }
    }

    /// The text exposition.
    pub fn render(&self) -> String {
        let mut text = String::new();
        // Writing into a String cannot fail.
        let _ = encode(&mut text, &self.registry);
        text
    }
}

/// The content type of [`Metrics::render`].
pub const CONTENT_TYPE: &str = "application/openmetrics-text; version=1.0.0; charset=utf-8";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_names_outcomes_and_skills() {
        let m = Metrics::new();
        m.mission_started();
        m.skill_ran("ReachIK", 1.5);
        m.skill_ran("ReachIK", f64::NAN);
        m.tick_period(0.02);
        m.mission_finished("success", None);
        let text = m.render();
        assert!(text.contains("jamb_tick_period_seconds_count 1"), "{text}");
        assert!(
            text.contains("jamb_missions_total{outcome=\"success\"} 1"),
            "{text}"
        );
        assert!(text.contains("jamb_missions_running 0"), "{text}");
        assert!(
            text.contains("jamb_skill_duration_seconds_count{skill=\"ReachIK\"} 1"),
            "{text}"
        );
        assert!(text.ends_with("# EOF\n"), "{text}");
    }
}

//! How steadily a mission's tree ticked: the wall-clock time between root ticks, kept for
//! the mission and summarised when it ends, so a mission layer (and the load bench) can see
//! whether serving requests slowed the tree below its rate.

use std::time::Instant;

use serde::Serialize;

/// Periods kept per mission (about an hour at the default 50 Hz); later ones are counted
/// in the summary's `ticks` but not in its percentiles.
pub const KEPT_PERIODS: usize = 200_000;

/// The summary of a mission's tick periods (milliseconds of wall time).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TickPeriods {
    /// Periods measured (root ticks after the first).
    pub ticks: u64,
    pub p50_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
}

/// Records the time between root ticks.
#[derive(Debug, Default)]
pub struct TickRecorder {
    last: Option<Instant>,
    periods: Vec<f32>,
    count: u64,
    max_s: f64,
}

impl TickRecorder {
    /// A root tick happened at `now`; returns the period since the previous one (s).
    pub fn tick(&mut self, now: Instant) -> Option<f64> {
        let period = self.last.map(|t| now.duration_since(t).as_secs_f64());
        self.last = Some(now);
        if let Some(p) = period {
            self.count += 1;
            self.max_s = self.max_s.max(p);
            if self.periods.len() < KEPT_PERIODS {
                self.periods.push(p as f32);
            }
        }
        period
    }

    /// The summary so far; `None` before two ticks.
    pub fn summary(&self) -> Option<TickPeriods> {
        if self.periods.is_empty() {
            return None;
        }
        let mut sorted = self.periods.clone();
        sorted.sort_by(f32::total_cmp);
        let at = |q: f64| f64::from(sorted[((sorted.len() - 1) as f64 * q).round() as usize]);
        Some(TickPeriods {
            ticks: self.count,
            p50_ms: at(0.5) * 1e3,
            p99_ms: at(0.99) * 1e3,
            max_ms: self.max_s * 1e3,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn periods_are_the_gaps_between_ticks() {
        let mut r = TickRecorder::default();
        let t0 = Instant::now();
        assert_eq!(r.tick(t0), None);
        assert_eq!(r.summary(), None);
        // 49 gaps of 20 ms, then one of 70 ms.
        let mut at = t0;
        for k in 0..50 {
            let gap = if k == 49 { 70 } else { 20 };
            at += Duration::from_millis(gap);
            let period = r.tick(at).unwrap();
            assert!((period - gap as f64 / 1e3).abs() < 1e-9);
        }
        let s = r.summary().unwrap();
        assert_eq!(s.ticks, 50);
        assert!((s.p50_ms - 20.0).abs() < 1e-3, "{s:?}");
        assert!((s.p99_ms - 70.0).abs() < 1e-3, "{s:?}");
        assert!((s.max_ms - 70.0).abs() < 1e-6, "{s:?}");
    }
}

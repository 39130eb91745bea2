//! What `jamb run` shows while a tree runs. On a terminal: one line updated in place (robot
//! time, recoveries so far, the active node's path cut to the terminal's width), with phase
//! changes and recoveries printed as lines above it. Off a terminal: only those lines.
//! Verbose: every status change of every node as a line as well. Recoveries of one node
//! from one reason in a burst (a step retried at once) print as one line with a count.

use std::io::IsTerminal;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::bt::{Status, TraceEvent};
use crate::mission::progress::EventSink;
use crate::mission::Progress;

/// The progress display of one run; [`RunProgress::finish`] clears the line before the
/// report is printed.
pub struct RunProgress {
    bar: Option<ProgressBar>,
    lines: Arc<Mutex<Lines>>,
}

/// Robot seconds after which a burst of like recoveries is printed.
const BURST_S: f64 = 0.5;

impl RunProgress {
    /// A display on standard error and the sink that feeds it. `verbose` adds a line for
    /// every status change.
    pub fn start(verbose: bool) -> (RunProgress, EventSink) {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("{spinner} {wide_msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner()),
            );
            bar.enable_steady_tick(Duration::from_millis(120));
            bar
        });
        let lines = Arc::new(Mutex::new(Lines {
            bar: bar.clone(),
            verbose,
            phase: String::new(),
            recoveries: 0,
            burst: None,
            width: 80,
            updates: 0,
        }));
        let fed = lines.clone();
        let sink: EventSink = Box::new(move |p: &Progress, e: &TraceEvent| {
            if let Ok(mut lines) = fed.lock() {
                lines.on_event(p, e);
            }
        });
        (RunProgress { bar, lines }, sink)
    }

    /// Prints what is pending and clears the progress line.
    pub fn finish(&self) {
        if let Ok(mut lines) = self.lines.lock() {
            lines.flush();
        }
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// Like recoveries not printed yet: one node failing for one reason, again and again.
struct Burst {
    path: String,
    reason: String,
    first: u32,
    last: u32,
    time_s: f64,
    line: String,
}

struct Lines {
    bar: Option<ProgressBar>,
    verbose: bool,
    phase: String,
    recoveries: u32,
    burst: Option<Burst>,
    /// The terminal's width, read again every few hundred updates (a resize shows soon).
    width: usize,
    updates: u64,
}

impl Lines {
    fn flush(&mut self) {
        if let Some(b) = self.burst.take() {
            let numbers = if b.first == b.last {
                format!("fault {}", b.first)
            } else {
                format!(
                    "recoveries {}-{} ({} times)",
                    b.first,
                    b.last,
                    b.last - b.first + 1
                )
            };
            self.print(format!("[{:7.1} s] {numbers}: {}", b.time_s, b.line));
        }
    }

    fn print(&self, line: String) {
        match &self.bar {
            Some(bar) => bar.println(line),
            None => eprintln!("{line}"),
        }
    }

    fn on_event(&mut self, p: &Progress, e: &TraceEvent) {
        let at = format!("[{:7.1} s]", p.time_s);
        if self
            .burst
            .as_ref()
            .is_some_and(|b| p.time_s > b.time_s + BURST_S)
        {
            self.flush();
        }
        if self.verbose {
            self.flush();
            self.print(format!("{at} {}", event_line(e)));
        }
        if p.phase != self.phase {
            self.flush();
            self.phase = p.phase.clone();
            self.print(format!("{at} phase: {}", phase_label(&p.phase)));
        }
        if p.recoveries > self.recoveries {
            self.recoveries = p.recoveries;
            let reason = e.reason.as_ref();
            let code = reason.map_or("Failed", |r| r.code.as_ref());
            match &mut self.burst {
                Some(b) if b.path == e.node.path && b.reason == code => b.last = p.recoveries,
                _ => {
                    self.flush();
                    self.burst = Some(Burst {
                        path: e.node.path.clone(),
                        reason: code.to_string(),
                        first: p.recoveries,
                        last: p.recoveries,
                        time_s: p.time_s,
                        line: format!(
                            "{} failed with {code}{}",
                            e.node.path,
                            reason
                                .filter(|r| !r.message.is_empty())
                                .map(|r| format!(": {}", r.message))
                                .unwrap_or_default()
                        ),
                    });
                }
            }
        }
        if self.bar.is_some() && e.node.is_leaf {
            if self.updates.is_multiple_of(256) {
                self.width = console::Term::stderr().size().1 as usize;
            }
            self.updates += 1;
        }
        if let Some(bar) = &self.bar {
            if e.node.is_leaf {
                let head = format!(
                    "{:7.1} s  {} {}  ",
                    p.time_s,
                    p.recoveries,
                    if p.recoveries == 1 {
                        "recovery"
                    } else {
                        "recoveries"
                    }
                );
                let width = self.width;
                let room = width.saturating_sub(head.chars().count() + 3);
                bar.set_message(format!("{head}{}", shorten_path(&p.active_path, room)));
            }
        }
    }
}

/// One status change as a line: `path: running -> failure (Reason)`.
fn event_line(e: &TraceEvent) -> String {
    let reason = e
        .reason
        .as_ref()
        .map(|r| format!(" ({})", r.code))
        .unwrap_or_default();
    let halted = if e.halted && e.to == Status::Idle {
        " (halted)"
    } else {
        ""
    };
    format!("{}: {} -> {}{reason}{halted}", e.node.path, e.from, e.to)
}

/// A phase as people read it: its step's name (`GraspHandle` for
/// `OpenDoor/Sequence/GraspHandle`).
fn phase_label(phase: &str) -> &str {
    phase.rsplit('/').next().unwrap_or(phase)
}

/// The end of a node path that fits in `room` characters, cut at a `/` and marked `…/`
/// (the leaf is what changes; the front repeats).
pub fn shorten_path(path: &str, room: usize) -> String {
    if path.chars().count() <= room {
        return path.to_string();
    }
    let mut tail = String::new();
    for segment in path.rsplit('/') {
        let candidate = if tail.is_empty() {
            segment.to_string()
        } else {
            format!("{segment}/{tail}")
        };
        if candidate.chars().count() + 2 > room {
            break;
        }
        tail = candidate;
    }
    if tail.is_empty() {
        // Not even the leaf fits: its last characters.
        let leaf: Vec<char> = path.chars().collect();
        let keep = room.saturating_sub(1).min(leaf.len());
        return format!("…{}", leaf[leaf.len() - keep..].iter().collect::<String>());
    }
    format!("…/{tail}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_path_keeps_its_leaf_and_fits() {
        let path =
            "OpenDoor/Sequence/recover_slips/Sequence/StepUntilOpen/ReactiveSequence/IsHolding";
        assert_eq!(shorten_path(path, 200), path);
        let short = shorten_path(path, 40);
        assert!(short.chars().count() <= 40, "{short}");
        assert!(
            short.starts_with("…/") && short.ends_with("/ReactiveSequence/IsHolding"),
            "{short}"
        );
        assert_eq!(shorten_path(path, 6), "…lding");
        assert_eq!(shorten_path(path, 0), "…");
    }

    #[test]
    fn a_phase_reads_as_its_step() {
        assert_eq!(phase_label("OpenDoor/Sequence/GraspHandle"), "GraspHandle");
        assert_eq!(phase_label("Grasp"), "Grasp");
    }
}

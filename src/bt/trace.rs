//! Trace events: every status change of every node, for observers.

use std::io::Write;
use std::sync::Arc;
use std::time::Duration;

use serde::Serialize;

use super::node::NodeInfo;
use super::status::{Failure, Status};

/// One status change of one node.
#[derive(Debug, Clone)]
pub struct TraceEvent {
    /// The root tick during which it happened (1 for the first tick).
    pub tick: u64,
    /// The tree clock's time.
    pub time: Duration,
    pub node: Arc<NodeInfo>,
    pub from: Status,
    pub to: Status,
    /// The failure reason, when `to` is `Failure`.
    pub reason: Option<Failure>,
    /// True when the change is a halt of a running node.
    pub halted: bool,
}

/// The JSON-lines form of an event (one object a line).
#[derive(Debug, Serialize)]
pub struct TraceRecord<'a> {
    pub tick: u64,
    pub time_ms: f64,
    pub id: usize,
    pub path: &'a str,
    pub kind: &'a str,
    pub name: &'a str,
    pub from: Status,
    pub to: Status,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<&'a str>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub halted: bool,
}

impl TraceEvent {
    pub fn record(&self) -> TraceRecord<'_> {
        TraceRecord {
            tick: self.tick,
            time_ms: self.time.as_secs_f64() * 1e3,
            id: self.node.id,
            path: &self.node.path,
            kind: &self.node.kind,
            name: &self.node.name,
            from: self.from,
            to: self.to,
            reason: self.reason.as_ref().map(|r| r.code.as_ref()),
            message: self.reason.as_ref().map(|r| r.message.as_ref()),
            halted: self.halted,
        }
    }

    /// One readable line: `[tick 3 | 0.030 s] path: running -> failure (Code: msg)`.
    pub fn to_line(&self) -> String {
        let mut line = format!(
            "[tick {} | {:.3} s] {}: {} -> {}",
            self.tick,
            self.time.as_secs_f64(),
            self.node.path,
            self.from,
            self.to
        );
        if self.halted {
            line.push_str(" (halted)");
        }
        if let Some(reason) = &self.reason {
            line.push_str(&format!(" ({reason})"));
        }
        line
    }
}

/// Receives the tree's events. Observers run inside the tick, so they must be quick.
pub trait Observer: Send {
    fn on_event(&mut self, event: &TraceEvent);
    /// Called whenever a node's behaviour is ticked (not when a pre-condition
    /// decided for it), with its status before the tick; only observers that
    /// count ticks need it.
    fn on_node_tick(&mut self, _node: &Arc<NodeInfo>, _before: Status) {}
    /// Called after each root tick.
    fn on_root_tick(&mut self, _tick: u64, _status: Status) {}
}

/// Writes every event as one JSON object a line.
pub struct JsonLinesObserver<W: Write + Send> {
    out: W,
}

impl<W: Write + Send> JsonLinesObserver<W> {
    pub fn new(out: W) -> Self {
        JsonLinesObserver { out }
    }
}

impl<W: Write + Send> Observer for JsonLinesObserver<W> {
    fn on_event(&mut self, event: &TraceEvent) {
        if let Ok(line) = serde_json::to_string(&event.record()) {
            // A trace file that cannot be written must not stop the robot.
            let _ = writeln!(self.out, "{line}");
        }
    }

    fn on_root_tick(&mut self, _tick: u64, status: Status) {
        if status != Status::Running {
            let _ = self.out.flush();
        }
    }
}

/// Prints a readable live log of leaf changes and failures to a writer
/// (usually the terminal's standard error).
pub struct LogObserver<W: Write + Send> {
    out: W,
    leaves_only: bool,
}

impl<W: Write + Send> LogObserver<W> {
    pub fn new(out: W, leaves_only: bool) -> Self {
        LogObserver { out, leaves_only }
    }
}

impl<W: Write + Send> Observer for LogObserver<W> {
    fn on_event(&mut self, event: &TraceEvent) {
        if event.to == Status::Idle && !event.halted {
            return;
        }
        if self.leaves_only && !event.node.is_leaf && event.to != Status::Failure {
            return;
        }
        let _ = writeln!(self.out, "{}", event.to_line());
    }
}

/// Keeps every event in memory (for tests and reports).
#[derive(Default)]
pub struct EventLog {
    pub events: Vec<TraceEvent>,
}

impl Observer for EventLog {
    fn on_event(&mut self, event: &TraceEvent) {
        self.events.push(event.clone());
    }
}

/// An observer shared with the code that reads it after the run.
impl<O: Observer> Observer for Arc<std::sync::Mutex<O>> {
    fn on_event(&mut self, event: &TraceEvent) {
        if let Ok(mut inner) = self.lock() {
            inner.on_event(event);
        }
    }

    fn on_node_tick(&mut self, node: &Arc<NodeInfo>, before: Status) {
        if let Ok(mut inner) = self.lock() {
            inner.on_node_tick(node, before);
        }
    }

    fn on_root_tick(&mut self, tick: u64, status: Status) {
        if let Ok(mut inner) = self.lock() {
            inner.on_root_tick(tick, status);
        }
    }
}

//! Reading trace files: an optional first line `{"tree": [outline]}`, then one
//! event a line as written by the JSON-lines observer.

use serde::{Deserialize, Serialize};

use crate::bt::status::Status;
use crate::bt::tree::OutlineNode;

/// The key of the header line that carries the tree's outline.
pub const TRACE_HEADER_KEY: &str = "tree";

/// One event line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceLine {
    pub tick: u64,
    pub time_ms: f64,
    pub id: usize,
    pub path: String,
    pub kind: String,
    pub name: String,
    pub from: Status,
    pub to: Status,
    #[serde(default)]
    pub reason: Option<String>,
    #[serde(default)]
    pub message: Option<String>,
    #[serde(default)]
    pub halted: bool,
}

impl TraceLine {
    pub fn from_event(e: &crate::bt::trace::TraceEvent) -> Self {
        TraceLine {
            tick: e.tick,
            time_ms: e.time.as_secs_f64() * 1e3,
            id: e.node.id,
            path: e.node.path.clone(),
            kind: e.node.kind.clone(),
            name: e.node.name.clone(),
            from: e.from,
            to: e.to,
            reason: e.reason.as_ref().map(|r| r.code.to_string()),
            message: e.reason.as_ref().map(|r| r.message.to_string()),
            halted: e.halted,
        }
    }
}

/// A whole trace.
#[derive(Debug, Clone, Default)]
pub struct TraceFile {
    pub nodes: Vec<OutlineNode>,
    pub events: Vec<TraceLine>,
}

#[derive(Deserialize)]
struct Header {
    tree: Vec<OutlineNode>,
}

/// Reads a trace; without a header the outline is rebuilt from the paths of
/// the nodes that have events. Bad lines are errors with their line number.
pub fn read_trace(text: &str) -> Result<TraceFile, String> {
    let mut trace = TraceFile::default();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        if n == 0 && line.contains(&format!("\"{TRACE_HEADER_KEY}\"")) {
            let header: Header =
                serde_json::from_str(line).map_err(|e| format!("line 1: bad tree header: {e}"))?;
            trace.nodes = header.tree;
            continue;
        }
        let event: TraceLine =
            serde_json::from_str(line).map_err(|e| format!("line {}: {e}", n + 1))?;
        trace.events.push(event);
    }
    if trace.nodes.is_empty() {
        trace.nodes = outline_from_paths(&trace.events);
    }
    Ok(trace)
}

fn outline_from_paths(events: &[TraceLine]) -> Vec<OutlineNode> {
    let mut nodes: Vec<OutlineNode> = Vec::new();
    let mut seen = std::collections::BTreeMap::new();
    let mut ordered: Vec<&TraceLine> = events.iter().collect();
    ordered.sort_by_key(|e| e.id);
    for e in ordered {
        if seen.contains_key(&e.path) {
            continue;
        }
        let parent_path = e.path.rsplit_once('/').map(|(p, _)| p.to_string());
        let parent = parent_path.and_then(|p| seen.get(&p).copied());
        seen.insert(e.path.clone(), e.id);
        nodes.push(OutlineNode {
            id: e.id,
            parent,
            path: e.path.clone(),
            kind: e.kind.clone(),
            name: e.name.clone(),
            is_leaf: parent.is_some()
                && !events
                    .iter()
                    .any(|o| o.path.starts_with(&format!("{}/", e.path))),
            role: None,
        });
    }
    nodes
}

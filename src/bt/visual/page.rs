//! The HTML page of a run: the tree, a scrubbable timeline and per-node
//! counts, in one self-contained file (no external scripts or styles).

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use crate::bt::status::Status;
use crate::bt::tree::OutlineNode;

use super::figure::from_outline;
use super::palette;
use super::svg::{escape, figure_svg};
use super::trace_file::TraceFile;

const STYLE: &str = r#"
body { font-family: sans-serif; margin: 0; background: #fafafa; color: #222; }
header { padding: 10px 16px; background: #263238; color: #eceff1; }
header h1 { font-size: 18px; margin: 0 0 4px 0; }
#controls { padding: 8px 16px; background: #eceff1; position: sticky; top: 0; z-index: 2; }
#controls input[type=range] { width: 60%; vertical-align: middle; }
.scroll { overflow: auto; padding: 8px 16px; }
svg.tree g.node[data-children] { cursor: pointer; }
svg.tree g.node.folded rect.box { stroke-width: 2.5; }
.faded { opacity: 0.8; }
svg.tree.fit { max-width: 100%; height: auto; }
#controls button { margin-left: 12px; }
svg.timeline text { font-size: 11px; }
svg.timeline .bar-success { fill: #66bb6a; }
svg.timeline .bar-failure { fill: #e57373; }
svg.timeline .bar-halted { fill: #ffa726; }
svg.timeline .bar-running { fill: #fdd835; }
svg.timeline .bar-skipped { fill: #b0bec5; }
svg.timeline #cursor { stroke: #1e88e5; stroke-width: 2; }
table { border-collapse: collapse; font-size: 12px; }
td, th { border: 1px solid #cfd8dc; padding: 2px 6px; text-align: left; }
"#;

/// What happened to each node over the run.
struct NodeSummary {
    starts: usize,
    halts: usize,
    last: Option<Status>,
    reasons: BTreeSet<String>,
}

fn summarise(trace: &TraceFile) -> BTreeMap<usize, NodeSummary> {
    let mut out: BTreeMap<usize, NodeSummary> = BTreeMap::new();
    for e in &trace.events {
        let s = out.entry(e.id).or_insert(NodeSummary {
            starts: 0,
            halts: 0,
            last: None,
            reasons: BTreeSet::new(),
        });
        if e.from == Status::Idle && e.to != Status::Idle {
            s.starts += 1;
        }
        if e.halted {
            s.halts += 1;
        }
        if e.to != Status::Idle {
            s.last = Some(e.to);
        }
        if let Some(r) = &e.reason {
            s.reasons.insert(r.clone());
        }
    }
    out
}

/// One leaf's running intervals: (first tick, last tick, outcome class).
fn intervals(trace: &TraceFile, id: usize) -> Vec<(u64, u64, &'static str)> {
    let mut out = Vec::new();
    let mut open: Option<u64> = None;
    for e in trace.events.iter().filter(|e| e.id == id) {
        match e.to {
            Status::Running => open = open.or(Some(e.tick)),
            Status::Success | Status::Failure | Status::Skipped => {
                let class = match e.to {
                    Status::Success => "bar-success",
                    Status::Failure => "bar-failure",
                    _ => "bar-skipped",
                };
                out.push((open.take().unwrap_or(e.tick), e.tick, class));
            }
            Status::Idle if e.halted => {
                out.push((open.take().unwrap_or(e.tick), e.tick, "bar-halted"))
            }
            Status::Idle => {}
        }
    }
    if let Some(start) = open {
        let end = trace.events.last().map_or(start, |e| e.tick);
        out.push((start, end, "bar-running"));
    }
    out
}

fn timeline(trace: &TraceFile) -> String {
    let leaves: Vec<&OutlineNode> = trace
        .nodes
        .iter()
        .filter(|n| n.is_leaf && trace.events.iter().any(|e| e.id == n.id))
        .collect();
    let last_tick = trace.events.last().map_or(1, |e| e.tick.max(1));
    let label_w = 260.0;
    let tick_w = (900.0 / last_tick as f64).clamp(2.0, 40.0);
    let row_h = 18.0;
    let width = label_w + tick_w * (last_tick as f64 + 1.0) + 20.0;
    let height = row_h * (leaves.len() as f64 + 1.0) + 10.0;
    let mut out = String::new();
    let _ = writeln!(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"timeline\" width=\"{width:.0}\" height=\"{height:.0}\" data-tick-width=\"{tick_w}\" data-label-width=\"{label_w}\">");
    for (row, leaf) in leaves.iter().enumerate() {
        let y = row_h * row as f64 + 4.0;
        let _ = writeln!(
            out,
            "<text x=\"4\" y=\"{:.1}\"><title>{}</title>{}</text>",
            y + 12.0,
            escape(&leaf.path),
            escape(&leaf.name)
        );
        for (a, b, class) in intervals(trace, leaf.id) {
            let x = label_w + tick_w * (a as f64 - 1.0);
            let w = (tick_w * (b - a + 1) as f64).max(2.0);
            let _ = writeln!(out, "<rect class=\"bar {class}\" x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{:.1}\"><title>{} ticks {a}–{b}</title></rect>", row_h - 4.0, escape(&leaf.name));
        }
    }
    let axis_y = row_h * leaves.len() as f64 + 14.0;
    let _ = writeln!(
        out,
        "<text x=\"4\" y=\"{axis_y:.1}\">tick 1 … {last_tick}</text>"
    );
    let _ = writeln!(
        out,
        "<line id=\"cursor\" x1=\"{label_w}\" x2=\"{label_w}\" y1=\"0\" y2=\"{height:.0}\"/>"
    );
    out.push_str("</svg>\n");
    out
}

const SCRIPT: &str = r#"
const NODES = JSON.parse(document.getElementById('nodes-data').textContent);
let EVENTS = JSON.parse(document.getElementById('events-data').textContent);
const slider = document.getElementById('tick');
const tickLabel = document.getElementById('tick-label');
function statusAt(tick) {
  const state = {};
  for (const e of EVENTS) {
    if (e.tick > tick) break;
    const s = state[e.id] || { shown: 'idle', faded: false };
    if (e.to === 'idle') {
      if (e.halted) { s.shown = 'halted'; s.faded = false; } else { s.faded = true; }
    } else { s.shown = e.to; s.faded = false; }
    state[e.id] = s;
  }
  return state;
}
function render(tick) {
  const state = statusAt(tick);
  for (const n of NODES) {
    const g = document.getElementById('n' + n.id);
    if (!g) continue;
    const s = state[n.id] || { shown: 'idle', faded: false };
    // Keep the role and fold classes; only the status changes with the tick.
    for (const c of [...g.classList]) {
      if (c.startsWith('status-') || c === 'faded') g.classList.remove(c);
    }
    g.classList.add('status-' + s.shown);
    if (s.faded) g.classList.add('faded');
  }
  tickLabel.textContent = 'tick ' + tick + ' / ' + slider.max;
  const tl = document.querySelector('svg.timeline');
  const cursor = document.getElementById('cursor');
  if (tl && cursor) {
    const x = Number(tl.dataset.labelWidth) + Number(tl.dataset.tickWidth) * (tick - 0.5);
    cursor.setAttribute('x1', x); cursor.setAttribute('x2', x);
  }
}
slider.addEventListener('input', () => render(Number(slider.value)));
const treeSvg = document.querySelector('svg.tree');
const fitButton = document.getElementById('fit');
treeSvg.classList.add('fit');
fitButton.addEventListener('click', () => {
  treeSvg.classList.toggle('fit');
  fitButton.textContent = treeSvg.classList.contains('fit') ? 'actual size' : 'fit to width';
});
// Folding: a click on a box with children hides them and moves the rows
// below up; the edges to the moved rows are redrawn.
function relayout() {
  const d = treeSvg.dataset;
  const rowH = Number(d.rowHeight), boxH = Number(d.boxHeight), indent = Number(d.indent);
  let bottom = 0;
  for (const section of treeSvg.querySelectorAll('g.section')) {
    let y = Number(section.dataset.top);
    let hiddenBelow = Infinity;
    const tops = [];
    for (const g of section.querySelectorAll('g.node')) {
      const depth = Number(g.dataset.depth);
      if (depth > hiddenBelow) { g.style.display = 'none'; continue; }
      hiddenBelow = Infinity;
      g.style.display = '';
      g.setAttribute('transform', 'translate(' + g.dataset.x + ',' + y + ')');
      tops[depth] = y;
      const edge = g.querySelector('path.edge');
      if (edge && depth > 0) {
        const up = y - tops[depth - 1];
        edge.setAttribute('d', 'M' + (8 - indent) + ',' + (boxH - up) + ' V' + (boxH / 2) + ' H0');
      }
      if (g.classList.contains('folded')) hiddenBelow = depth;
      y += rowH;
    }
    bottom = y - (rowH - boxH);
  }
  const height = Math.ceil(bottom + Number(d.margin));
  const width = treeSvg.viewBox.baseVal.width;
  treeSvg.setAttribute('height', height);
  treeSvg.setAttribute('viewBox', '0 0 ' + width + ' ' + height);
}
treeSvg.addEventListener('click', (event) => {
  const g = event.target.closest('g.node[data-children]');
  if (!g) return;
  const folded = g.classList.toggle('folded');
  const mark = g.querySelector('text.fold');
  if (mark) mark.textContent = folded ? '+' : '−';
  relayout();
});
render(Number(slider.value));
document.body.dataset.ready = String(document.querySelectorAll('svg.tree g.node').length);
if (window.LIVE_URL) {
  const source = new EventSource(window.LIVE_URL);
  source.onmessage = (m) => {
    const e = JSON.parse(m.data);
    EVENTS.push(e);
    if (Number(slider.max) < e.tick) slider.max = e.tick;
    slider.value = slider.max;
    render(Number(slider.max));
  };
}
"#;

fn json_script(id: &str, value: &impl serde::Serialize) -> String {
    let json = serde_json::to_string(value)
        .unwrap_or_else(|_| "[]".into())
        .replace("</", "<\\/");
    format!("<script type=\"application/json\" id=\"{id}\">{json}</script>\n")
}

fn page(title: &str, subtitle: &str, trace: &TraceFile, live_url: Option<&str>) -> String {
    let summary = summarise(trace);
    let class = |i: usize| {
        let id = trace.nodes[i].id;
        match summary.get(&id).and_then(|s| s.last) {
            Some(status) => format!("status-{status}"),
            None => "status-idle".into(),
        }
    };
    let label = |i: usize| match summary.get(&trace.nodes[i].id) {
        Some(s) => {
            let mut l = format!("started {}", s.starts);
            if s.halts > 0 {
                l.push_str(&format!(", halted {}", s.halts));
            }
            if let Some(r) = s.reasons.iter().next() {
                l.push_str(&format!(", {r}"));
            }
            l
        }
        None => String::new(),
    };
    let last_tick = trace.events.last().map_or(0, |e| e.tick);
    let mut html = String::new();
    let _ = write!(html, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}{}</style></head><body>\n", escape(title), palette::page_css());
    let _ = writeln!(
        html,
        "<header><h1>{}</h1><div>{}</div></header>",
        escape(title),
        escape(subtitle)
    );
    let _ = writeln!(html, "<div id=\"controls\"><input type=\"range\" id=\"tick\" min=\"0\" max=\"{last_tick}\" value=\"{last_tick}\"> <span id=\"tick-label\"></span><button id=\"fit\">actual size</button></div>");
    let _ = writeln!(
        html,
        "<div class=\"scroll\">{}</div>",
        figure_svg(&from_outline(&trace.nodes, &class, &label))
    );
    let _ = writeln!(
        html,
        "<h3 style=\"margin:8px 16px\">Timeline</h3><div class=\"scroll\">{}</div>",
        timeline(trace)
    );
    html.push_str("<h3 style=\"margin:8px 16px\">Nodes</h3><div class=\"scroll\"><table><tr><th>path</th><th>kind</th><th>last</th><th>starts</th><th>halts</th><th>failure reasons</th></tr>\n");
    for n in &trace.nodes {
        if let Some(s) = summary.get(&n.id) {
            let reasons: Vec<&str> = s.reasons.iter().map(String::as_str).collect();
            let _ = writeln!(
                html,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(&n.path),
                escape(&n.kind),
                s.last.map_or("", |l| l.as_str()),
                s.starts,
                s.halts,
                escape(&reasons.join(", "))
            );
        }
    }
    html.push_str("</table></div>\n");
    html.push_str(&json_script("nodes-data", &trace.nodes));
    html.push_str(&json_script("events-data", &trace.events));
    if let Some(url) = live_url {
        let _ = writeln!(
            html,
            "<script>window.LIVE_URL = {};</script>",
            serde_json::to_string(url).unwrap_or_default()
        );
    }
    let _ = write!(html, "<script>{SCRIPT}</script>\n</body></html>\n");
    html
}

/// The page of a finished (or partial) run.
pub fn run_page(title: &str, trace: &TraceFile) -> String {
    let ticks = trace.events.last().map_or(0, |e| e.tick);
    let subtitle = format!(
        "{} nodes, {} events, {ticks} ticks",
        trace.nodes.len(),
        trace.events.len()
    );
    page(title, &subtitle, trace, None)
}

/// The page served while a tree runs: it follows the server-sent events at `events_url`.
pub fn live_page(title: &str, trace: &TraceFile, events_url: &str) -> String {
    page(title, "live", trace, Some(events_url))
}

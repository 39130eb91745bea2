//! The tree as an SVG graph: one `<g class="node">` per node, edges from
//! each parent's bottom to its children's tops.

use std::fmt::Write as _;

use crate::bt::tree::OutlineNode;

use super::layout::layout;

pub const NODE_W: f64 = 150.0;
pub const NODE_H: f64 = 44.0;
const COL_W: f64 = 165.0;
const ROW_H: f64 = 84.0;
const MARGIN: f64 = 20.0;

pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn short(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_string()
    } else {
        let cut: String = text.chars().take(max - 1).collect();
        format!("{cut}…")
    }
}

/// Draws the outline; `fill(i)` gives each node's CSS class suffix
/// (`status-success`, ...) and `label(i)` an optional third line.
pub fn tree_svg(
    nodes: &[OutlineNode],
    class: &dyn Fn(usize) -> String,
    label: &dyn Fn(usize) -> String,
) -> String {
    let places = layout(nodes);
    let cols = places.iter().map(|p| p.x).fold(0.0, f64::max) + 1.0;
    let rows = places.iter().map(|p| p.y).fold(0.0, f64::max) + 1.0;
    let width = cols * COL_W + 2.0 * MARGIN;
    let height = rows * ROW_H + 2.0 * MARGIN;
    let center = |i: usize| {
        (
            MARGIN + places[i].x * COL_W + COL_W / 2.0,
            MARGIN + places[i].y * ROW_H,
        )
    };
    let index: std::collections::HashMap<usize, usize> =
        nodes.iter().enumerate().map(|(i, n)| (n.id, i)).collect();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"tree\" viewBox=\"0 0 {width:.0} {height:.0}\" width=\"{width:.0}\" height=\"{height:.0}\" font-family=\"sans-serif\">"
    );
    out.push_str("<g class=\"edges\">\n");
    for (i, n) in nodes.iter().enumerate() {
        if let Some(&p) = n.parent.and_then(|p| index.get(&p)) {
            let (x1, y1) = center(p);
            let (x2, y2) = center(i);
            let (y1, mid) = (y1 + NODE_H, (y1 + NODE_H + y2) / 2.0);
            let _ = writeln!(out, "<path class=\"edge\" d=\"M{x1:.1},{y1:.1} C{x1:.1},{mid:.1} {x2:.1},{mid:.1} {x2:.1},{y2:.1}\"/>");
        }
    }
    out.push_str("</g>\n<g class=\"nodes\">\n");
    for (i, n) in nodes.iter().enumerate() {
        let (cx, y) = center(i);
        let x = cx - NODE_W / 2.0;
        let title = format!("{} ({})", n.path, n.kind);
        let name_line = if n.name != n.kind {
            format!("\"{}\"", short(&n.name, 22))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "<g class=\"node {}\" id=\"n{}\" data-id=\"{}\"><title>{}</title><rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{NODE_W}\" height=\"{NODE_H}\" rx=\"7\"/><text x=\"{cx:.1}\" y=\"{:.1}\" text-anchor=\"middle\" class=\"kind\">{}</text><text x=\"{cx:.1}\" y=\"{:.1}\" text-anchor=\"middle\" class=\"name\">{}</text><text x=\"{cx:.1}\" y=\"{:.1}\" text-anchor=\"middle\" class=\"label\">{}</text></g>",
            class(i),
            n.id,
            n.id,
            escape(&title),
            y + 15.0,
            escape(&short(&n.kind, 22)),
            y + 28.0,
            escape(&name_line),
            y + 40.0,
            escape(&label(i)),
        );
    }
    out.push_str("</g>\n</svg>\n");
    out
}

//! An indented outline: one row per node, indented by depth, sections one
//! under another. It reads like the tree file, its width is set by the
//! deepest node and its text rather than by the number of leaves, and a
//! page can fold a node by hiding rows and moving the rest up.

use super::figure::Figure;

/// One row's height, a box's height, and the indent per depth (px).
pub const ROW_H: f64 = 28.0;
pub const BOX_H: f64 = 22.0;
pub const INDENT: f64 = 22.0;
pub const MARGIN: f64 = 16.0;
/// The room a section's heading takes above its first row.
pub const HEADING_H: f64 = 34.0;
/// Between one section's last row and the next heading.
pub const SECTION_GAP: f64 = 14.0;
/// The row at the top naming the role colours.
pub const LEGEND_H: f64 = 26.0;
/// Where an edge leaves its parent's box, from the box's left.
pub const EDGE_X: f64 = 8.0;
/// Text past these lengths is cut with `…` (the full text is on hover).
pub const LABEL_MAX: usize = 44;
pub const DETAIL_MAX: usize = 96;
/// The room the fold mark takes at the right of a box.
pub const FOLD_W: f64 = 16.0;

/// Average advance of a bold 12 px and a plain 11 px character in common
/// sans-serif fonts (wide ones such as DejaVu Sans included), with margin.
const LABEL_CHAR_W: f64 = 7.8;
const DETAIL_CHAR_W: f64 = 6.6;
/// The label's left (past the role stripe) and right padding in a box.
pub const LABEL_X: f64 = 11.0;
const LABEL_PAD_RIGHT: f64 = 9.0;

/// Where one item is drawn: its box's top left and width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placed {
    pub x: f64,
    pub y: f64,
    pub box_w: f64,
    /// The depth drawn (one below the parent even if the figure skips levels).
    pub depth: usize,
    /// How many items are nested under it (0 for a leaf).
    pub descendants: usize,
    /// The top of the box it hangs from, when it has a parent.
    pub parent_y: Option<f64>,
}

/// A section's heading baseline and the top of its first row.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionPlace {
    pub heading_y: Option<f64>,
    pub top: f64,
    pub items: Vec<Placed>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub sections: Vec<SectionPlace>,
    pub width: f64,
    pub height: f64,
}

/// `text` cut to `max` characters, ending in `…` when cut.
pub fn shown(text: &str, max: usize) -> String {
    let text = text.replace('\n', " ");
    if text.chars().count() <= max {
        text
    } else {
        let cut: String = text.chars().take(max.saturating_sub(1)).collect();
        format!("{cut}…")
    }
}

pub fn label_width(label: &str, foldable: bool) -> f64 {
    let chars = shown(label, LABEL_MAX).chars().count() as f64;
    let fold = if foldable { FOLD_W } else { 0.0 };
    (LABEL_X + chars * LABEL_CHAR_W + LABEL_PAD_RIGHT + fold).max(48.0)
}

pub fn detail_width(detail: &str) -> f64 {
    shown(detail, DETAIL_MAX).chars().count() as f64 * DETAIL_CHAR_W
}

/// Places every item of the figure.
pub fn layout(figure: &Figure) -> Layout {
    let mut y = MARGIN + LEGEND_H;
    let mut width: f64 = 0.0;
    let mut sections = Vec::with_capacity(figure.sections.len());
    for (s, section) in figure.sections.iter().enumerate() {
        if s > 0 {
            y += SECTION_GAP;
        }
        let heading_y = section.heading.as_ref().map(|h| {
            width = width.max(MARGIN + h.chars().count() as f64 * 9.0);
            y + 20.0
        });
        if heading_y.is_some() {
            y += HEADING_H;
        }
        let top = y;
        let items = &section.items;
        let mut placed = Vec::with_capacity(items.len());
        // The top of the last box at each depth: a child hangs from the
        // nearest one above it at the depth above its own.
        let mut tops: Vec<f64> = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let descendants = items[i + 1..]
                .iter()
                .take_while(|n| n.depth > item.depth)
                .count();
            let depth = item.depth.min(tops.len());
            tops.truncate(depth);
            let parent_y = depth.checked_sub(1).map(|d| tops[d]);
            tops.push(y);
            let x = MARGIN + depth as f64 * INDENT;
            let box_w = label_width(&item.label, figure.foldable && descendants > 0);
            let right = x + box_w + 8.0 + detail_width(&item.detail);
            width = width.max(right);
            placed.push(Placed {
                x,
                y,
                box_w,
                depth,
                descendants,
                parent_y,
            });
            y += ROW_H;
        }
        sections.push(SectionPlace {
            heading_y,
            top,
            items: placed,
        });
    }
    Layout {
        sections,
        width: (width + MARGIN).ceil(),
        height: (y - (ROW_H - BOX_H) + MARGIN).ceil(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::registry::Role;
    use crate::bt::visual::figure::{Item, Section};

    fn item(depth: usize) -> Item {
        Item {
            id: String::new(),
            depth,
            role: Role::Action,
            label: "Kind".into(),
            detail: String::new(),
            title: String::new(),
            class: String::new(),
        }
    }

    #[test]
    fn rows_follow_each_other_and_children_hang_from_their_parent() {
        let figure = Figure {
            sections: vec![Section {
                heading: None,
                anchor: None,
                items: vec![item(0), item(1), item(2), item(1)],
            }],
            foldable: false,
        };
        let l = layout(&figure);
        let p = &l.sections[0].items;
        let top = MARGIN + LEGEND_H;
        assert_eq!(p[0].y, top);
        assert_eq!(p[3].y, top + 3.0 * ROW_H);
        assert_eq!(p[2].x, MARGIN + 2.0 * INDENT);
        assert_eq!(p[3].parent_y, Some(p[0].y));
        assert_eq!(p[2].parent_y, Some(p[1].y));
        assert_eq!(p[0].parent_y, None);
        assert_eq!(p[0].descendants, 3);
        assert_eq!(p[1].descendants, 1);
        assert_eq!(l.height, (top + 3.0 * ROW_H + BOX_H + MARGIN).ceil());
    }

    #[test]
    fn a_depth_that_skips_levels_is_drawn_one_deeper_than_its_parent() {
        let figure = Figure {
            sections: vec![Section {
                items: vec![item(0), item(3)],
                ..Section::default()
            }],
            foldable: false,
        };
        let p = &layout(&figure).sections[0].items;
        assert_eq!(p[1].x, MARGIN + INDENT);
        assert_eq!(p[1].parent_y, Some(p[0].y));
    }

    #[test]
    fn long_text_is_cut() {
        assert_eq!(shown("abcdef", 4), "abc…");
        assert_eq!(shown("a\nb", 4), "a b");
    }
}

//! A figure drawn as one self-contained SVG: every colour, font and size is
//! a presentation attribute, so the file looks the same opened alone in a
//! browser or an editor as inside the run page (whose style sheet only
//! overrides the box fills with statuses). Each node is a
//! `<g class="node">` placed by a `translate`, holding its hover `<title>`,
//! the edge up to its parent, its box, role stripe and text.

use std::fmt::Write as _;

use super::figure::{Figure, Item};
use super::layout::{
    layout, shown, Placed, BOX_H, DETAIL_MAX, EDGE_X, FOLD_W, INDENT, LABEL_MAX, LABEL_X, MARGIN,
    ROW_H,
};
use super::palette;
use crate::bt::registry::Role;

/// Text or an attribute value made safe for the SVG (and the page holding it).
pub fn escape(text: &str) -> String {
    crate::bt::xml_writer::escaped(text, true)
}

const FONTS: &str = "DejaVu Sans, Verdana, Helvetica, Arial, sans-serif";

/// The SVG document of `figure`.
pub fn figure_svg(figure: &Figure) -> String {
    let l = layout(figure);
    let (w, h) = (l.width, l.height);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"tree\" viewBox=\"0 0 {w} {h}\" \
         width=\"{w}\" height=\"{h}\" font-family=\"{FONTS}\" font-size=\"12\" \
         data-row-height=\"{ROW_H}\" data-box-height=\"{BOX_H}\" data-indent=\"{INDENT}\" \
         data-margin=\"{MARGIN}\">"
    );
    let _ = writeln!(
        out,
        "<rect class=\"background\" x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"{}\"/>",
        palette::BACKGROUND
    );
    legend(&mut out);
    for (section, place) in figure.sections.iter().zip(&l.sections) {
        let anchor = section
            .anchor
            .as_ref()
            .map(|a| format!(" id=\"{}\"", escape(a)))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "<g class=\"section\"{anchor} data-top=\"{}\">",
            place.top
        );
        if let (Some(heading), Some(y)) = (&section.heading, place.heading_y) {
            let _ = writeln!(
                out,
                "<text class=\"heading\" x=\"{MARGIN}\" y=\"{y}\" font-size=\"15\" \
                 font-weight=\"bold\" fill=\"{}\">{}</text>",
                palette::HEADING,
                escape(heading)
            );
        }
        for (item, p) in section.items.iter().zip(&place.items) {
            node(&mut out, item, p, figure.foldable);
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

/// The role colours, named, across the top.
fn legend(out: &mut String) {
    out.push_str("<g class=\"legend\">");
    let mut x = MARGIN;
    for role in Role::ALL {
        let _ = write!(
            out,
            "<rect x=\"{x}\" y=\"{MARGIN}\" width=\"10\" height=\"12\" rx=\"2\" fill=\"{}\"/>\
             <text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"{}\">{}</text>",
            palette::role(role).stripe,
            x + 14.0,
            MARGIN + 10.5,
            palette::DETAIL_TEXT,
            role.name()
        );
        x += 24.0 + role.name().len() as f64 * 7.0;
    }
    out.push_str("</g>\n");
}

fn node(out: &mut String, item: &Item, p: &Placed, foldable: bool) {
    let colours = palette::role(item.role);
    let class = if item.class.is_empty() {
        String::new()
    } else {
        format!(" {}", escape(&item.class))
    };
    let children = if p.descendants > 0 {
        format!(" data-children=\"{}\"", p.descendants)
    } else {
        String::new()
    };
    let _ = write!(
        out,
        "<g class=\"node role-{}{class}\" id=\"{}\" data-depth=\"{}\" data-x=\"{}\"{children} \
         transform=\"translate({},{})\"><title>{}</title>",
        item.role.name(),
        escape(&item.id),
        p.depth,
        p.x,
        p.x,
        p.y,
        escape(&item.title)
    );
    if let Some(parent_y) = p.parent_y {
        let _ = write!(
            out,
            "<path class=\"edge\" d=\"M{},{} V{} H0\" fill=\"none\" stroke=\"{}\" \
             stroke-width=\"1.5\"/>",
            EDGE_X - INDENT,
            BOX_H - (p.y - parent_y),
            BOX_H / 2.0,
            palette::EDGE
        );
    }
    let _ = write!(
        out,
        "<rect class=\"box\" x=\"0\" y=\"0\" width=\"{}\" height=\"{BOX_H}\" rx=\"4\" \
         fill=\"{}\" stroke=\"{}\" stroke-width=\"1\"/>\
         <rect class=\"stripe\" x=\"0\" y=\"0\" width=\"5\" height=\"{BOX_H}\" rx=\"2\" fill=\"{}\"/>\
         <text class=\"label\" x=\"{LABEL_X}\" y=\"15.5\" font-weight=\"bold\" fill=\"{}\">{}</text>",
        p.box_w,
        colours.fill,
        palette::BOX_STROKE,
        colours.stripe,
        palette::TEXT,
        escape(&shown(&item.label, LABEL_MAX)),
    );
    if foldable && p.descendants > 0 {
        let _ = write!(
            out,
            "<text class=\"fold\" x=\"{}\" y=\"15.5\" text-anchor=\"middle\" fill=\"{}\">−</text>",
            p.box_w - FOLD_W / 2.0 - 2.0,
            palette::DETAIL_TEXT
        );
    }
    if !item.detail.is_empty() {
        let _ = write!(
            out,
            "<text class=\"detail\" x=\"{}\" y=\"15.5\" font-size=\"11\" fill=\"{}\">{}</text>",
            p.box_w + 8.0,
            palette::DETAIL_TEXT,
            escape(&shown(&item.detail, DETAIL_MAX))
        );
    }
    out.push_str("</g>\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bt::visual::figure::Section;

    fn item(depth: usize, role: Role, label: &str, detail: &str) -> Item {
        Item {
            id: format!("n{label}{depth}"),
            depth,
            role,
            label: label.into(),
            detail: detail.into(),
            title: format!("Main/{label}\nports & <more>"),
            class: String::new(),
        }
    }

    fn figure() -> Figure {
        Figure {
            sections: vec![
                Section {
                    heading: Some("Main — main tree".into()),
                    anchor: Some("tree-Main".into()),
                    items: vec![
                        item(0, Role::Control, "Sequence", ""),
                        item(1, Role::Condition, "IsHolding", "_skipIf: a < b"),
                        item(1, Role::SubTree, "→ Grasp", "hold: {hold}"),
                    ],
                },
                Section {
                    heading: Some("Grasp — subtree, used once".into()),
                    anchor: Some("tree-Grasp".into()),
                    items: vec![
                        item(0, Role::Decorator, "Inverter", ""),
                        item(1, Role::Action, "Reach", &"x".repeat(300)),
                    ],
                },
            ],
            foldable: false,
        }
    }

    #[test]
    fn the_svg_parses_and_carries_its_labels_and_every_colour() {
        let svg = figure_svg(&figure());
        let doc = roxmltree::Document::parse(&svg).expect("well-formed XML");
        let root = doc.root_element();
        assert_eq!(
            root.tag_name().namespace(),
            Some("http://www.w3.org/2000/svg")
        );
        for a in ["viewBox", "width", "height", "font-family"] {
            assert!(root.attribute(a).is_some(), "{a}");
        }
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or_default().to_string())
            .collect();
        for label in [
            "Sequence",
            "IsHolding",
            "→ Grasp",
            "_skipIf: a < b",
            "Grasp — subtree, used once",
        ] {
            assert!(texts.iter().any(|t| t == label), "{label} in {texts:?}");
        }
        assert!(
            texts.iter().all(|t| t.chars().count() <= DETAIL_MAX),
            "long text is cut"
        );
        // Self-contained: no style sheet to lean on, every shape and text
        // says how it is painted.
        assert!(!svg.contains("<style"));
        for n in doc.descendants().filter(|n| n.is_element()) {
            if ["rect", "text", "path"].contains(&n.tag_name().name()) {
                assert!(n.attribute("fill").is_some(), "{n:?} has a fill");
            }
            if n.has_tag_name("path") {
                assert!(n.attribute("stroke").is_some(), "an edge has a stroke");
            }
        }
        let titles = doc
            .descendants()
            .filter(|n| n.has_tag_name("title"))
            .count();
        assert_eq!(titles, 5, "each node has a hover title");
        let fills: std::collections::BTreeSet<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("box"))
            .filter_map(|n| n.attribute("fill"))
            .collect();
        assert_eq!(fills.len(), 5, "each role its own colour: {fills:?}");
    }

    #[test]
    fn every_role_is_named_in_the_legend() {
        let svg = figure_svg(&Figure::default());
        for role in Role::ALL {
            assert!(svg.contains(&format!(">{}</text>", role.name())));
        }
        assert!(roxmltree::Document::parse(&svg).is_ok());
    }
}

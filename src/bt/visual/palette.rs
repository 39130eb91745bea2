//! The colours of every picture, in one place: `jamb tree --svg` writes them
//! as presentation attributes and `jamb show`'s page as CSS, so the two
//! cannot drift apart.

use std::fmt::Write as _;

use crate::bt::registry::Role;
use crate::bt::status::Status;

/// How a node of one role is drawn: a stripe on the box's left edge (the
/// same on every picture) and the box's fill when no run colours it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RoleColours {
    pub stripe: &'static str,
    pub fill: &'static str,
}

pub fn role(role: Role) -> RoleColours {
    let (stripe, fill) = match role {
        Role::Control => ("#1e88e5", "#e3f2fd"),
        Role::Decorator => ("#8e24aa", "#f3e5f5"),
        Role::Action => ("#00897b", "#e0f2f1"),
        Role::Condition => ("#ef6c00", "#fff3e0"),
        Role::SubTree => ("#5d4037", "#efebe9"),
    };
    RoleColours { stripe, fill }
}

/// The fill of a box on the run page, by the node's last status.
pub fn status_fill(status: Status) -> &'static str {
    match status {
        Status::Success => "#a5d6a7",
        Status::Failure => "#ef9a9a",
        Status::Running => "#fff59d",
        Status::Skipped => "#cfd8dc",
        Status::Idle => "#eceff1",
    }
}

/// A halted node's fill (halted is an event, not a status).
pub const HALTED_FILL: &str = "#ffcc80";

/// Text, box outlines, edges and the background.
pub const TEXT: &str = "#212121";
pub const DETAIL_TEXT: &str = "#455a64";
pub const BOX_STROKE: &str = "#455a64";
pub const EDGE: &str = "#90a4ae";
pub const BACKGROUND: &str = "#ffffff";
pub const HEADING: &str = "#263238";

/// The page's rules for boxes coloured by status (they override the fill
/// the SVG carries) and for the legend.
pub fn page_css() -> String {
    let mut css = String::new();
    for status in [
        Status::Success,
        Status::Failure,
        Status::Running,
        Status::Skipped,
        Status::Idle,
    ] {
        let _ = writeln!(
            css,
            ".status-{status} rect.box {{ fill: {} !important; }}",
            status_fill(status)
        );
    }
    let _ = writeln!(
        css,
        ".status-halted rect.box {{ fill: {HALTED_FILL} !important; }}"
    );
    css.push_str(".status-skipped rect.box { stroke-dasharray: 4 2; }\n");
    css
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_role_has_its_own_colours() {
        let stripes: std::collections::BTreeSet<_> =
            Role::ALL.iter().map(|r| role(*r).stripe).collect();
        let fills: std::collections::BTreeSet<_> =
            Role::ALL.iter().map(|r| role(*r).fill).collect();
        assert_eq!(stripes.len(), Role::ALL.len());
        assert_eq!(fills.len(), Role::ALL.len());
    }

    #[test]
    fn the_page_colours_boxes_by_status() {
        let css = page_css();
        assert!(css.contains(".status-failure rect.box { fill: #ef9a9a"));
        assert!(css.contains(".status-halted rect.box"));
    }
}

//! Where the base must not go while it opens a hinged door: into the wall the door is set in,
//! or into the panel, which swings with the hand. The panel is taken to run from the hinge
//! through the hand (the handle sits a few centimetres off its face) for the door's width.

use nalgebra::Vector2;

use crate::navigation::{FloorPlan, Obstacle};

/// The walls and the swinging panel the base keeps its footprint clear of.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseKeepOut {
    /// The walls beside the doorway (without the panel), or the door's whole plane while
    /// the hinge is not known.
    pub walls: FloorPlan,
    /// The hinge axis on the floor and the panel's length from it, erring long (m), once the
    /// model is a hinge.
    pub panel: Option<(Vector2<f64>, f64)>,
    /// The room the base's centre needs from any of them (m): the footprint radius and a
    /// margin.
    pub radius: f64,
    /// A floor line (point, unit direction) the base should drift towards while it follows
    /// the door: the doorway's middle, for a door it will follow through.
    pub drift_to: Option<(Vector2<f64>, Vector2<f64>)>,
}

/// The panel's thickness the keep-out counts, with the handle's standoff (m).
const PANEL_WIDTH: f64 = 0.1;

impl BaseKeepOut {
    /// Whether the base centred at `base` keeps clear while the hand is at `hand`.
    pub fn allows(&self, base: &Vector2<f64>, hand: &Vector2<f64>) -> bool {
        if self.walls.clearance(base).0 < self.radius {
            return false;
        }
        let Some((hinge, length)) = self.panel else {
            return true;
        };
        let Some(along) = (hand - hinge).try_normalize(1e-6) else {
            return true;
        };
        Obstacle::segment("panel", hinge, hinge + along * length, PANEL_WIDTH)
            .is_none_or(|panel| panel.distance(base) >= self.radius)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_base_keeps_off_the_wall_and_the_panel_the_hand_swings() {
        // A wall along x = 1 beside a doorway from y = 0.45 (hinge) down to y = -0.45.
        let walls = FloorPlan {
            obstacles: vec![Obstacle::segment(
                "w",
                Vector2::new(1.1, 0.45),
                Vector2::new(1.1, 3.0),
                0.2,
            )
            .unwrap()],
        };
        let keep_out = BaseKeepOut {
            walls,
            panel: Some((Vector2::new(1.0, 0.45), 0.9)),
            radius: 0.235,
            drift_to: None,
        };
        // The panel pulled open 90° runs from the hinge to (0.1, 0.45), the hand on it.
        let hand = Vector2::new(0.3, 0.4);
        assert!(keep_out.allows(&Vector2::new(0.3, 0.0), &hand));
        assert!(
            !keep_out.allows(&Vector2::new(0.3, 0.3), &hand),
            "on the panel"
        );
        assert!(
            !keep_out.allows(&Vector2::new(0.8, 1.5), &hand),
            "in the wall"
        );
    }
}

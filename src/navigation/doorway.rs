//! A doorway as the robot knows it after opening its door: the hinge (the learned model's
//! axis), the door's plane and inward normal (the handle frame it first grasped), the door's
//! width (hinge to handle, plus the handle's usual distance from the free edge) and its
//! opening now. The wall is taken to run on in the door's plane on both sides: a room door
//! is set in a wall, and nothing the robot learned says how far it goes.

use nalgebra::Vector2;

use super::floor_plan::{FloorPlan, Obstacle};
use crate::learning::OpenDirection;

/// Which side of the door's plane a point is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DoorwaySide {
    /// Where the robot grasped the door.
    Near,
    /// Beyond the doorway.
    Far,
}

/// The estimated doorway, in `odom`'s floor plane.
#[derive(Debug, Clone, PartialEq)]
pub struct DoorwayEstimate {
    /// The hinge axis on the floor, in the door's front face.
    pub hinge: Vector2<f64>,
    /// Unit direction from the hinge to the free edge of the closed door.
    pub along: Vector2<f64>,
    /// Unit normal of the door's plane, pointing away from the side it was grasped from.
    pub inward: Vector2<f64>,
    /// Hinge to free edge (m).
    pub width: f64,
    /// The door's opening now (rad).
    pub opening: f64,
    pub opens: OpenDirection,
}

/// What the estimate assumes about the things it does not measure.
#[derive(Debug, Clone, PartialEq)]
pub struct DoorwayParams {
    /// The wall's depth behind the door's front face (m, default 0.2: a panel and a wall).
    pub wall_depth: f64,
    /// How far the wall is taken to run on either side of the doorway (m, default 2.5).
    pub wall_extent: f64,
    /// The panel's thickness (m, default 0.06).
    pub panel_thickness: f64,
}

impl Default for DoorwayParams {
    fn default() -> Self {
        DoorwayParams {
            wall_depth: 0.2,
            wall_extent: 2.5,
            panel_thickness: 0.06,
        }
    }
}

impl DoorwayEstimate {
    /// Unit direction from the hinge along the open panel.
    pub fn panel_direction(&self) -> Vector2<f64> {
        let side = match self.opens {
            OpenDirection::Pull => -self.inward,
            OpenDirection::Push => self.inward,
        };
        self.along * self.opening.cos() + side * self.opening.sin()
    }

    /// The middle of the doorway in the door's plane.
    pub fn middle(&self) -> Vector2<f64> {
        self.hinge + self.along * (self.width / 2.0)
    }

    /// A point `beyond` metres past the door's plane (negative: in front of it), moved
    /// `lateral` metres from the doorway's middle towards the free edge.
    pub fn point(&self, beyond: f64, lateral: f64) -> Vector2<f64> {
        self.middle() + self.inward * beyond + self.along * lateral
    }

    /// Which side of the door's plane `p` is on.
    pub fn side(&self, p: &Vector2<f64>) -> DoorwaySide {
        if (p - self.hinge).dot(&self.inward) > 0.0 {
            DoorwaySide::Far
        } else {
            DoorwaySide::Near
        }
    }

    /// The walls on either side of the doorway and the open panel.
    pub fn floor_plan(&self, params: &DoorwayParams) -> FloorPlan {
        let depth = self.inward * (params.wall_depth / 2.0);
        let free_edge = self.hinge + self.along * self.width;
        let extent = self.along * params.wall_extent;
        let panel_end = self.hinge + self.panel_direction() * self.width;
        let obstacles = [
            Obstacle::segment(
                "wall beside the hinge",
                self.hinge - extent + depth,
                self.hinge + depth,
                params.wall_depth,
            ),
            Obstacle::segment(
                "wall beside the free edge",
                free_edge + depth,
                free_edge + extent + depth,
                params.wall_depth,
            ),
            Obstacle::segment("door panel", self.hinge, panel_end, params.panel_thickness),
        ];
        FloorPlan {
            obstacles: obstacles.into_iter().flatten().collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doorway(opens: OpenDirection) -> DoorwayEstimate {
        // A door in the plane x = 1, seen from x < 1, hinged at y = 0.45, 0.9 m wide, open 90°.
        DoorwayEstimate {
            hinge: Vector2::new(1.0, 0.45),
            along: Vector2::new(0.0, -1.0),
            inward: Vector2::new(1.0, 0.0),
            width: 0.9,
            opening: std::f64::consts::FRAC_PI_2,
            opens,
        }
    }

    #[test]
    fn a_pulled_panel_stands_on_the_near_side_and_a_pushed_one_beyond() {
        let pulled = doorway(OpenDirection::Pull);
        let end = pulled.hinge + pulled.panel_direction() * pulled.width;
        assert!((end - Vector2::new(0.1, 0.45)).norm() < 1e-12);
        assert_eq!(pulled.side(&end), DoorwaySide::Near);
        let pushed = doorway(OpenDirection::Push);
        let end = pushed.hinge + pushed.panel_direction() * pushed.width;
        assert_eq!(pushed.side(&end), DoorwaySide::Far);
        assert!((pushed.middle() - Vector2::new(1.0, 0.0)).norm() < 1e-12);
        assert_eq!(pushed.side(&pushed.point(1.0, 0.0)), DoorwaySide::Far);
    }

    #[test]
    fn the_floor_plan_leaves_the_doorway_free_and_blocks_the_wall() {
        let plan = doorway(OpenDirection::Push).floor_plan(&DoorwayParams::default());
        assert_eq!(plan.obstacles.len(), 3);
        // The doorway's middle is clear of the walls by nearly half the door.
        let (room, _) = plan.clearance(&Vector2::new(1.0, 0.0));
        assert!(room > 0.35, "{room}");
        // A point in the wall beside the doorway is inside an obstacle.
        assert_eq!(plan.clearance(&Vector2::new(1.1, 1.0)).0, 0.0);
        assert_eq!(plan.clearance(&Vector2::new(1.1, -1.0)).0, 0.0);
    }
}

//! A doorway as the robot knows it after opening its door: the hinge (the learned model's
//! axis), the door's plane and inward normal (the handle frame it first grasped), the door's
//! width (hinge to handle, plus a distance to the free edge: short for the jamb, long for
//! the panel, so that either errs on the side of room) and its
//! opening now. The wall is taken to run on in the door's plane on both sides: a room door
//! is set in a wall, and nothing the robot learned says how far it goes.

use nalgebra::{Isometry3, Vector2, Vector3};

use super::floor_plan::{FloorPlan, Obstacle};
use crate::learning::{ArticulationModel, OpenDirection};

/// How far a panel may run on beyond the grasped point (m): a lever's grip centre sits up
/// to about 0.2 m from the free edge.
pub const PANEL_BEYOND_HANDLE: f64 = 0.25;

/// The open panel's name in a floor plan.
const PANEL: &str = "door panel";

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
    /// Hinge to the jamb on the free edge's side (m): no more than the door is wide.
    pub width: f64,
    /// Hinge to the panel's free edge (m): no less than the panel is long.
    pub panel_length: f64,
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
    /// The doorway from the learned model, the handle frame first grasped (z into the door)
    /// and the opening; `edge_margin` is the handle's distance from the free edge.
    pub fn from_model(
        model: &ArticulationModel,
        anchor: &Isometry3<f64>,
        opening: f64,
        opens: OpenDirection,
        edge_margin: f64,
    ) -> Result<DoorwayEstimate, String> {
        let ArticulationModel::Revolute { center, axis, .. } = model else {
            return Err(format!(
                "a {} door has no doorway to go through",
                model.kind().name()
            ));
        };
        if axis.normalize().z.abs() < 0.9 {
            return Err("the hinge axis is not upright".into());
        }
        let flat = |v: Vector3<f64>| Vector2::new(v.x, v.y);
        let hinge = flat(*center);
        let inward = flat(anchor.rotation * Vector3::z())
            .try_normalize(1e-6)
            .ok_or("the door's normal is vertical")?;
        let handle = flat(anchor.translation.vector);
        let in_plane = handle - inward * (handle - hinge).dot(&inward);
        let radius = (in_plane - hinge).norm();
        let along = (in_plane - hinge)
            .try_normalize(1e-6)
            .ok_or("the handle is on the hinge axis")?;
        if !opening.is_finite() {
            return Err("the opening is not finite".into());
        }
        Ok(DoorwayEstimate {
            hinge,
            along,
            inward,
            width: radius + edge_margin,
            panel_length: radius + PANEL_BEYOND_HANDLE,
            opening,
            opens,
        })
    }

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

    /// The walls on either side of the doorway, without the panel.
    pub fn walls(&self, params: &DoorwayParams) -> FloorPlan {
        let mut plan = self.floor_plan(params);
        plan.obstacles.retain(|o| o.name != PANEL);
        plan
    }

    /// The walls on either side of the doorway and the open panel.
    pub fn floor_plan(&self, params: &DoorwayParams) -> FloorPlan {
        let depth = self.inward * (params.wall_depth / 2.0);
        let free_edge = self.hinge + self.along * self.width;
        let extent = self.along * params.wall_extent;
        let panel_end = self.hinge + self.panel_direction() * self.panel_length;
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
            Obstacle::segment(PANEL, self.hinge, panel_end, params.panel_thickness),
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
            panel_length: 0.9,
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

//! Moving the base on the floor: a plan of known obstacles as rectangles, shortest paths for
//! the base's disc footprint over a grid, and the floor plan of a doorway as the robot
//! estimates it from the door it opened. Pure 2D geometry in `odom`'s floor plane.

pub mod doorway;
pub mod floor_plan;
pub mod grid_path;

pub use doorway::{DoorwayEstimate, DoorwaySide};
pub use floor_plan::{FloorPlan, Obstacle};
pub use grid_path::{plan_path, PathError, PathParams};

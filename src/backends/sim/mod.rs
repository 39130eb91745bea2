//! The built-in door world: a deterministic, seeded kinematic simulator of the HSR in a room
//! with revolute and prismatic doors, behind the robot interface. See DESIGN.md.

pub mod backend;
pub mod clock;
pub mod door;
pub mod ground_truth;
pub(crate) mod output;
pub mod render;
pub mod robot_model;
pub mod scene;
pub mod state;
pub mod world;

pub use backend::{planar_pose, SimBackend, SimError};
pub use ground_truth::{DoorTruth, GroundTruth};
pub use scene::Label;
pub use world::{WorldError, WorldSpec};

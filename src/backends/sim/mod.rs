//! The built-in door world: a deterministic, seeded kinematic simulator of the HSR in a room
//! with revolute and prismatic doors, behind the robot interface. See DESIGN.md and
//! `config/worlds/README.md`.
//!
//! Skills get [`SimBackend::robot`]; scoring code and tests keep the backend for
//! [`SimBackend::ground_truth`] and [`SimBackend::start_demonstration`]. Simulated time only
//! passes while commands or clock sleeps are awaited, so runs go as fast as the host allows.
//!
//! ```
//! use jamb::backends::sim::SimBackend;
//!
//! let sim = SimBackend::default_home().unwrap();
//! let robot = sim.robot();
//! futures::executor::block_on(async {
//!     robot.camera.point_head(0.0, -0.3).await.unwrap();
//!     let frame = robot.camera.capture().await.unwrap();
//!     assert_eq!(frame.cloud.points().len(), 640 * 480);
//! });
//! let door = sim.ground_truth().door("room_door").unwrap();
//! assert!(door.latched && !door.open);
//! ```

pub mod backend;
pub mod clock;
pub mod contacts;
pub mod door;
pub mod faults;
pub mod ground_truth;
pub mod label_boxes;
pub(crate) mod output;
pub mod pushing;
pub mod render;
pub mod robot_model;
pub mod scene;
pub mod state;
pub mod world;

pub use backend::{planar_pose, SimBackend, SimError};
pub use ground_truth::{DoorTruth, GroundTruth};
pub use scene::Label;
pub use world::{WorldError, WorldSpec};

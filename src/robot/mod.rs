//! The robot model: URDF loading, forward kinematics, Jacobians, inverse kinematics and
//! collision checking. All of it is pure functions over a loaded [`RobotModel`].

pub mod chain;
pub mod error;
pub mod hsr;
pub mod ik;
pub mod jacobian;
pub mod kinematics;
pub mod model;
pub mod urdf_loader;

pub use chain::KinematicChain;
pub use error::ModelError;
pub use model::{Geometry, Joint, JointDrive, JointKind, Link, LinkGeometry, RobotModel, Variable};

//! The robot model: URDF loading, forward kinematics, Jacobians, inverse kinematics and
//! collision checking. All of it is pure functions over a loaded [`RobotModel`].
//!
//! - [`RobotModel::from_urdf_file`] loads any URDF (revolute, continuous, prismatic, fixed and
//!   mimic joints); `q` holds one value per independent joint ([`RobotModel::variables`]).
//! - [`kinematics`] gives the pose of every link (or one) at `q`; [`KinematicChain`] flattens
//!   the path from a base link to a tip link for fast FK and [`jacobian::chain_jacobian`].
//! - [`ik::IkSolver`] solves an [`ik::IkObjective`] (pose, position, free-axis, or your own) over
//!   a chain; [`hsr::whole_body_ik`] is the HSR's `odom → hand_palm_link` solver whose base
//!   moves only when the arm alone cannot reach.
//! - [`collision::CollisionModel`] checks a configuration against world shapes and itself.

pub mod chain;
pub mod collision;
pub mod error;
pub mod hsr;

pub mod ik;
pub mod interface;
pub mod jacobian;
pub mod kinematics;
pub mod model;
pub mod urdf_loader;

pub use chain::KinematicChain;
pub use error::ModelError;
pub use model::{Geometry, Joint, JointDrive, JointKind, Link, LinkGeometry, RobotModel, Variable};

//! Inverse kinematics over any chain of any URDF: Levenberg–Marquardt on the geometric
//! Jacobian with joint limits enforced by an active set, weighted joints (the HSR base moves
//! only when the arm alone cannot reach), seeded random restarts, and a pluggable task error
//! ([`IkObjective`]) so constraints such as Task Space Regions can be added later.

pub mod objective;
pub mod solver;

pub use objective::{FreeAxisTarget, IkObjective, PoseTarget, PositionTarget, Residual};
pub use solver::{IkError, IkOptions, IkSolution, IkSolver};

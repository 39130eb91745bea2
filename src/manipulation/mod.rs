//! Manipulation: Task Space Regions (Berenson et al.; thesis 5.3.2), the drawer and hinged
//! door regions, projection onto them, and regions built from learned kinematic models.
//!
//! - [`tsr::Tsr`]: `T0_w`, `Tw_e`, bounds `Bw`; displacement and distance as thesis 5.3.2.2.
//! - [`tsr_chain::TsrChain`]: regions in series.
//! - [`door_regions`]: the thesis's drawer and hinged-door constraints and goals.
//! - [`projection::Projector`]: damped pseudo-inverse iteration onto a region.
//! - [`from_model::regions_from_model`]: regions from a revolute or prismatic model.
//! - [`stepping::SteppingPlanner`]: greedy waypoints along a constraint, base when needed.
//! - [`cbirrt::Cbirrt`]: a bidirectional RRT with projection into a goal region around
//!   obstacles, optionally under a path constraint.
//! - [`collision_world::ChainCollisionChecker`]: a chain's configurations against obstacle
//!   boxes and itself (parry3d), the validity check of both planners.
//! - [`opening_step::opening_step`]: one compliant step along a hypothesis (thesis Fig. 6.4).
//! - [`unlatch::unlatch`]: releasing a grasped handle by wrist torque (thesis 5.2.2).
//! - [`closer::feel_closer`]: whether a held door pulls back towards shut by itself.

pub mod base_keep_out;
pub mod cbirrt;
pub mod closer;
pub mod collision_world;
pub mod constrained_extend;
pub mod door_regions;
pub mod error;
pub mod from_model;
pub(crate) mod nearest;
pub mod opening_step;
pub mod projection;
pub mod shortcut;
pub mod stepping;
pub mod tsr;
pub mod tsr_chain;
pub mod unlatch;
pub mod wrench;

pub use base_keep_out::BaseKeepOut;
pub use cbirrt::{Cbirrt, CbirrtError, CbirrtParams, CbirrtPlan, CbirrtStats};
pub use closer::{feel_closer, CloserParams, CloserReading, FeelCloserError};
pub use collision_world::{
    ChainCollisionChecker, CollisionCheckParams, CollisionWorld, ObstacleBox,
};
pub use constrained_extend::ExtendParams;
pub use door_regions::{drawer_regions, hinged_door_regions, OpeningRegions};
pub use error::ManipulationError;
pub use from_model::regions_from_model;
pub use opening_step::{opening_step, OpeningStepError, OpeningStepParams, StepRecord};
pub use projection::{Projection, ProjectionOptions, Projector};
pub use stepping::{waypoint_regions, BaseFollow, SteppingError, SteppingParams, SteppingPlanner};
pub use tsr::{Bounds, Tsr};
pub use tsr_chain::{ChainDistance, ChainDistanceOptions, TsrChain};
pub use unlatch::{unlatch, Release, UnlatchError, UnlatchParams, UnlatchReport};
pub use wrench::Tare;

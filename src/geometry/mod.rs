//! SE(3) helpers on nalgebra: angle wrapping, RPY angles, 4x4 matrices, pose errors, named frame trees,
//! planes, and the one place where nalgebra values become the glam types parry3d uses.

pub mod angle;
pub mod error;
pub mod frame;
pub mod glam_convert;
pub mod plane;
pub mod pose;
pub mod rpy;

pub use angle::wrap_angle;
pub use error::GeometryError;
pub use frame::{FrameError, FrameTree};
pub use plane::Plane;
pub use pose::{
    isometry_from_row_major, isometry_to_row_major, pose_error, rotation_distance,
    translation_distance,
};
pub use rpy::{isometry_from_xyz_rpy, rotation_from_rpy};

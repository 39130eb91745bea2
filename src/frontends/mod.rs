//! Mission front-ends: the ways a mission layer reaches the [`crate::mission`] API. Each
//! starts, watches and cancels missions through [`crate::mission::Executive`] and its one
//! mission slot; none holds robot state of its own.

pub mod http;
pub mod mission_log;
pub mod mqtt;
pub mod ros2_action;

//! jamb: a behaviour-tree task executive for home service robots.
//!
//! `bt` is the engine and knows nothing about robots; the other modules are the
//! robot side. `docs/architecture.md` has the layers and who may import whom.

pub mod backends;
pub mod bt;
pub mod cli;
pub mod files;
pub mod frontends;
pub mod geometry;
pub mod learning;
pub mod manipulation;
pub mod mission;
pub mod navigation;
pub mod perception;
pub mod robot;
pub mod semantic_map;
pub mod skills;

//! jamb: a behaviour-tree task executive for home service robots.
//!
//! `bt` is the engine and knows nothing about robots; the other modules are the
//! robot side (see DESIGN.md for the layering).

pub mod backends;
pub mod bt;
pub mod cli;
pub mod geometry;
pub mod http;
pub mod learning;
pub mod manipulation;
pub mod mission;
pub mod perception;
pub mod robot;
pub mod semantic_map;
pub mod skills;

//! Pictures of trees and runs: the tree drawn as an SVG graph (top-down),
//! and a self-contained HTML page of a run with each node coloured by its
//! outcome, its start/halt counts and failure reasons, and a timeline of the
//! leaves that can be scrubbed to show the tree at any tick.

mod layout;
mod page;
mod svg;
mod trace_file;

pub use layout::{layout, Placement};
pub use page::{live_page, run_page};
pub use svg::tree_svg;
pub use trace_file::{read_trace, TraceFile, TraceLine, TRACE_HEADER_KEY};

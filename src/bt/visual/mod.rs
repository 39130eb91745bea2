//! Pictures of trees and runs: a tree drawn as a self-contained SVG (an
//! indented outline, subtrees drawn once and referenced, coloured by role),
//! and a self-contained HTML page of a run with the same picture, each node
//! coloured by its outcome and foldable, its start/halt counts and failure
//! reasons, and a timeline of the leaves that can be scrubbed to show the
//! tree at any tick.

mod definitions;
mod figure;
mod layout;
mod page;
mod palette;
mod svg;
mod trace_file;

pub use definitions::from_tree_set;
pub use figure::{from_outline, Figure, Item, Section};
pub use layout::{layout, Layout};
pub use page::{live_page, run_page};
pub use svg::figure_svg;
pub use trace_file::{read_trace, TraceFile, TraceLine, TRACE_HEADER_KEY};

//! YAML documents with positions: every node keeps the line and column where
//! it starts, so tree files can be checked with `file:line:column` errors.

mod node;
mod parse;
mod source;
mod to_value;

pub use node::{Mark, YamlKind, YamlNode};
pub use parse::{parse_documents, YamlSyntaxError};
pub use source::{source_notes, Comment, SourceNotes};
pub use to_value::plain_scalar_value;

//! Engine tests that need more than one module.

mod async_leaves;
mod halting;
mod loader_errors;
mod loader_fuzz;
mod loops;
mod precondition;
mod reasons;
mod switch;
mod tick_timing;
mod try_catch;

use crate::bt::{Registry, TreeSet};

/// Loads an inline tree document, panicking with the errors if it fails.
pub fn load(yaml: &str, registry: &Registry) -> TreeSet {
    TreeSet::load_str(yaml, "test.yaml", registry, None).unwrap_or_else(|e| panic!("{e}"))
}

/// The load errors of a document, as text.
pub fn errors(yaml: &str, registry: &Registry) -> String {
    match TreeSet::load_str(yaml, "test.yaml", registry, None) {
        Ok(_) => String::from("<loaded without errors>"),
        Err(e) => e.to_string(),
    }
}

/// The error of building a document's main tree (a builder refusing its
/// parameters), as text; load errors come first.
pub fn build_error(yaml: &str, registry: &Registry) -> String {
    let set = match TreeSet::load_str(yaml, "test.yaml", registry, None) {
        Ok(set) => set,
        Err(e) => return e.to_string(),
    };
    match set.instantiate(&set.main, Default::default()) {
        Ok(_) => String::from("<built without errors>"),
        Err(e) => e.to_string(),
    }
}

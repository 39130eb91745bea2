//! Control nodes: several children, BehaviorTree.CPP v4 semantics.

mod case_match;
mod fallback;
mod if_then_else;
mod parallel;
mod parallel_all;
mod reactive_fallback;
mod reactive_sequence;
mod sequence;
mod switch;
mod try_catch;
mod while_do_else;
mod yielding_chain;

pub use fallback::Fallback;
pub use if_then_else::IfThenElse;
pub use parallel::Parallel;
pub use parallel_all::ParallelAll;
pub use reactive_fallback::ReactiveFallback;
pub use reactive_sequence::ReactiveSequence;
pub use sequence::Sequence;
pub use switch::Switch;
pub use try_catch::TryCatch;
pub use while_do_else::WhileDoElse;
pub use yielding_chain::YieldingChain;

use super::node::{TickContext, TreeNode};

/// Halts every running child and resets all of them to `Idle`.
pub(crate) fn reset_children(children: &mut [TreeNode], cx: &mut TickContext<'_>) {
    for child in children {
        child.halt(cx);
    }
}

/// Halts and resets every child except the one at `keep`.
pub(crate) fn reset_others(children: &mut [TreeNode], keep: usize, cx: &mut TickContext<'_>) {
    for (i, child) in children.iter_mut().enumerate() {
        if i != keep {
            child.halt(cx);
        }
    }
}

/// A threshold as BehaviorTree.CPP reads it: negative counts from the end,
/// so -1 means "all children" and -2 "all but one".
pub(crate) fn threshold(value: i64, children: usize) -> usize {
    if value < 0 {
        (children as i64 + value + 1).max(0) as usize
    } else {
        value as usize
    }
}

use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::{reset_children, reset_others};

/// Ticks every child from the first on each tick, so earlier children act as
/// conditions that are re-checked while a later one runs.
///
/// - A child's `Running` halts every other child (a later one that was running
///   before is abandoned) and returns `Running`.
/// - A child's `Failure` halts all children and returns `Failure`.
/// - `Success` moves on; `Skipped` resets that child and moves on.
/// - All done: `Success`, or `Skipped` if every child was skipped.
pub struct ReactiveSequence {
    children: Vec<TreeNode>,
}

impl ReactiveSequence {
    pub fn new(children: Vec<TreeNode>) -> Self {
        ReactiveSequence { children }
    }
}

impl Behavior for ReactiveSequence {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let mut all_skipped = true;
        for index in 0..self.children.len() {
            let status = self.children[index].tick(cx);
            all_skipped &= status == Status::Skipped;
            match status {
                Status::Running => {
                    reset_others(&mut self.children, index, cx);
                    return Status::Running;
                }
                Status::Failure => {
                    reset_children(&mut self.children, cx);
                    return Status::Failure;
                }
                Status::Skipped => self.children[index].halt(cx),
                Status::Success | Status::Idle => {}
            }
        }
        reset_children(&mut self.children, cx);
        if all_skipped {
            Status::Skipped
        } else {
            Status::Success
        }
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

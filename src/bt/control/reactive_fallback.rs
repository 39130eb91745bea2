use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::{reset_children, reset_others};

/// Ticks every child from the first on each tick until one does not fail, so a
/// higher-priority child that starts to succeed or run pre-empts a later one.
///
/// - A child's `Running` halts every other child and returns `Running`.
/// - A child's `Success` halts all children and returns `Success`.
/// - `Failure` moves on; `Skipped` resets that child and moves on.
/// - Every child failed: `Failure`, or `Skipped` if all were skipped.
pub struct ReactiveFallback {
    children: Vec<TreeNode>,
}

impl ReactiveFallback {
    pub fn new(children: Vec<TreeNode>) -> Self {
        ReactiveFallback { children }
    }
}

impl Behavior for ReactiveFallback {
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
                Status::Success => {
                    reset_children(&mut self.children, cx);
                    return Status::Success;
                }
                Status::Skipped => self.children[index].halt(cx),
                Status::Failure | Status::Idle => {}
            }
        }
        reset_children(&mut self.children, cx);
        if all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        }
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

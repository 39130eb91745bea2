use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// Ticks its children in order, resuming at the running one.
///
/// - A child's `Running` returns `Running`; the next tick resumes that child
///   (earlier children are not ticked again).
/// - A child's `Failure` resets all children and returns `Failure`.
/// - `Success` or `Skipped` moves on to the next child in the same tick.
/// - When every child has finished: `Success`, or `Skipped` if all were skipped.
pub struct Sequence {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
}

impl Sequence {
    pub fn new(children: Vec<TreeNode>) -> Self {
        Sequence {
            children,
            current: 0,
            all_skipped: true,
            started: false,
        }
    }
}

impl Behavior for Sequence {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.started {
            self.all_skipped = true;
            self.started = true;
        }
        while self.current < self.children.len() {
            let status = self.children[self.current].tick(cx);
            self.all_skipped &= status == Status::Skipped;
            match status {
                Status::Running => return Status::Running,
                Status::Failure => {
                    reset_children(&mut self.children, cx);
                    self.current = 0;
                    self.started = false;
                    return Status::Failure;
                }
                Status::Success | Status::Skipped | Status::Idle => self.current += 1,
            }
        }
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.started = false;
        if self.all_skipped {
            Status::Skipped
        } else {
            Status::Success
        }
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.started = false;
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

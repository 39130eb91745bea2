use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// Tries its children in order until one succeeds, resuming at the running one.
///
/// - A child's `Running` returns `Running`; the next tick resumes that child.
/// - A child's `Success` resets all children and returns `Success`.
/// - `Failure` or `Skipped` moves on to the next child in the same tick.
/// - Every child failed: `Failure` (with the last child's reason), or
///   `Skipped` if all were skipped.
pub struct Fallback {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
}

impl Fallback {
    pub fn new(children: Vec<TreeNode>) -> Self {
        Fallback {
            children,
            current: 0,
            all_skipped: true,
            started: false,
        }
    }
}

impl Behavior for Fallback {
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
                Status::Success => {
                    reset_children(&mut self.children, cx);
                    self.current = 0;
                    self.started = false;
                    return Status::Success;
                }
                Status::Failure | Status::Skipped | Status::Idle => self.current += 1,
            }
        }
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.started = false;
        if self.all_skipped {
            Status::Skipped
        } else {
            Status::Failure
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

use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// A [`super::Fallback`] that hands control back between children, so a
/// long run of quickly failing children can be interrupted
/// (BehaviorTree.CPP's `AsyncFallback`).
///
/// - A child that fails in the tick it started in, with more children to
///   go, makes the node return `Running` and ask for a wake-up;
///   [`crate::bt::Tree::tick_once`] ticks the tree again at once and the next
///   child starts then.
/// - Otherwise as `Fallback`: `Running` resumes at the running child, a
///   `Success` resets all children, `Skipped` moves on in the same tick;
///   every child failed: `Failure` with the last child's reason.
pub struct AsyncFallback {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
}

impl AsyncFallback {
    pub fn new(children: Vec<TreeNode>) -> Self {
        AsyncFallback {
            children,
            current: 0,
            all_skipped: true,
            started: false,
        }
    }

    fn restart(&mut self, cx: &mut TickContext<'_>) {
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.started = false;
    }
}

impl Behavior for AsyncFallback {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.started {
            self.all_skipped = true;
            self.started = true;
        }
        let count = self.children.len();
        while self.current < count {
            let child = &mut self.children[self.current];
            let before = child.status();
            let status = child.tick(cx);
            self.all_skipped &= status == Status::Skipped;
            match status {
                Status::Running => return Status::Running,
                Status::Success => {
                    self.restart(cx);
                    return Status::Success;
                }
                Status::Failure => {
                    self.current += 1;
                    if before == Status::Idle && self.current < count {
                        cx.request_wake_now();
                        return Status::Running;
                    }
                }
                Status::Skipped | Status::Idle => self.current += 1,
            }
        }
        self.restart(cx);
        if self.all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        }
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.restart(cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

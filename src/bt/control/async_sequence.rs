use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// A [`super::Sequence`] that hands control back between children, so a
/// long run of quick children can be interrupted (BehaviorTree.CPP's
/// `AsyncSequence`).
///
/// - A child that succeeds in the tick it started in, with more children to
///   go, makes the node return `Running` and ask for a wake-up;
///   [`crate::bt::Tree::tick_once`] ticks the tree again at once and the next
///   child starts then.
/// - Otherwise as `Sequence`: `Running` resumes at the running child, a
///   `Failure` resets all children, `Skipped` moves on in the same tick.
pub struct AsyncSequence {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
}

impl AsyncSequence {
    pub fn new(children: Vec<TreeNode>) -> Self {
        AsyncSequence {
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

impl Behavior for AsyncSequence {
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
                Status::Failure => {
                    self.restart(cx);
                    return Status::Failure;
                }
                Status::Success => {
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
            Status::Success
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

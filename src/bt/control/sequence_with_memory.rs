use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// Like [`super::Sequence`], but a failure does not forget progress: the next
/// tick resumes at the child that failed, not at the first one.
///
/// - A child's `Failure` halts the children from the failed one on and returns
///   `Failure`; the completed children before it are not ticked again.
/// - A child that succeeds in the tick it started in, with more children to
///   go, makes the node return `Running` and ask for a wake-up, so the tree
///   can be halted between children; [`crate::bt::Tree::tick_once`] resumes it at once.
/// - Halting keeps the memory too (as BehaviorTree.CPP does); only finishing
///   every child with `Success`/`Skipped` starts over.
pub struct SequenceWithMemory {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
}

impl SequenceWithMemory {
    pub fn new(children: Vec<TreeNode>) -> Self {
        SequenceWithMemory {
            children,
            current: 0,
            all_skipped: true,
            started: false,
        }
    }
}

impl Behavior for SequenceWithMemory {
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
                    let from = self.current;
                    reset_children(&mut self.children[from..], cx);
                    self.started = false;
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
        let from = self.current.min(self.children.len());
        reset_children(&mut self.children[from..], cx);
        self.started = false;
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// Children in turn that hand control back between them: BehaviorTree.CPP's
/// `SequenceWithMemory`, `AsyncSequence` and `AsyncFallback`, which differ
/// only in the status that moves on to the next child and in whether they
/// remember their place.
///
/// - A child that ends with the moving-on status (`Success` for the
///   sequences, `Failure` for the fallback) in the tick it started in, with
///   more children to go, makes the node return `Running` and ask for a
///   wake-up, so the tree can be halted or re-checked between children;
///   [`crate::bt::Tree::tick_once`] ticks the tree again at once and the next
///   child starts then.
/// - A child that ends with the other status ends the node with it. With
///   memory (`SequenceWithMemory`) the children from that one on are halted
///   and the next tick resumes there, and a halt keeps the place too;
///   without, every child is reset and the next tick starts over.
/// - `Running` resumes at the running child, `Skipped` moves on in the same
///   tick; every child done: the moving-on status, or `Skipped` when all were
///   skipped.
pub struct YieldingChain {
    children: Vec<TreeNode>,
    current: usize,
    all_skipped: bool,
    started: bool,
    moves_on: Status,
    memory: bool,
}

impl YieldingChain {
    fn new(children: Vec<TreeNode>, moves_on: Status, memory: bool) -> Self {
        YieldingChain {
            children,
            current: 0,
            all_skipped: true,
            started: false,
            moves_on,
            memory,
        }
    }

    /// `SequenceWithMemory`: a failure or a halt keeps the place.
    pub fn sequence_with_memory(children: Vec<TreeNode>) -> Self {
        YieldingChain::new(children, Status::Success, true)
    }

    /// `AsyncSequence`: a failure or a halt starts over.
    pub fn async_sequence(children: Vec<TreeNode>) -> Self {
        YieldingChain::new(children, Status::Success, false)
    }

    /// `AsyncFallback`: a success or a halt starts over; all failed is a
    /// failure with the last child's reason.
    pub fn async_fallback(children: Vec<TreeNode>) -> Self {
        YieldingChain::new(children, Status::Failure, false)
    }

    /// Halts the children not yet done (all of them without memory, which
    /// also goes back to the first).
    fn stop(&mut self, cx: &mut TickContext<'_>) {
        let from = if self.memory {
            self.current.min(self.children.len())
        } else {
            0
        };
        reset_children(&mut self.children[from..], cx);
        if !self.memory {
            self.current = 0;
        }
        self.started = false;
    }
}

impl Behavior for YieldingChain {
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
                Status::Skipped | Status::Idle => self.current += 1,
                s if s == self.moves_on => {
                    self.current += 1;
                    if before == Status::Idle && self.current < count {
                        cx.request_wake_now();
                        return Status::Running;
                    }
                }
                other => {
                    self.stop(cx);
                    return other;
                }
            }
        }
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.started = false;
        if self.all_skipped {
            Status::Skipped
        } else {
            self.moves_on
        }
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.stop(cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

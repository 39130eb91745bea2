use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::{Failure, Status};

use super::reset_children;

/// `TryCatch: [try..., catch]` (BehaviorTree.CPP 4.10): the children but the
/// last run as a Sequence; when one fails, the last child runs as cleanup.
///
/// - All try children succeed (skipped ones are passed over): `Success`,
///   or `Skipped` when all were skipped.
/// - A try child fails: the try children are reset and the catch child is
///   ticked in the same tick until it finishes; then the node fails with
///   the try child's reason, whatever the catch child returned.
/// - `catch_on_halt: true`: a halt during the try block halts the try
///   children and ticks the catch child once (halted if it keeps running).
///   A halt during the catch does not start it again.
pub struct TryCatch {
    children: Vec<TreeNode>,
    catch_on_halt: Param<bool>,
    blackboard: Arc<Blackboard>,
    current: usize,
    skipped: usize,
    /// The try block's failure while the catch child runs.
    caught: Option<Failure>,
}

impl TryCatch {
    pub fn new(
        children: Vec<TreeNode>,
        catch_on_halt: Param<bool>,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        TryCatch {
            children,
            catch_on_halt,
            blackboard,
            current: 0,
            skipped: 0,
            caught: None,
        }
    }

    fn finish(&mut self, cx: &mut TickContext<'_>) {
        reset_children(&mut self.children, cx);
        self.current = 0;
        self.skipped = 0;
        self.caught = None;
    }

    fn tick_catch(&mut self, cx: &mut TickContext<'_>) -> Status {
        let last = self.children.len() - 1;
        if self.children[last].tick(cx) == Status::Running {
            return Status::Running;
        }
        let failure = self.caught.take();
        self.finish(cx);
        cx.fail(failure.unwrap_or_else(|| Failure::new("Failed", "TryCatch: the try block failed")))
    }
}

impl Behavior for TryCatch {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if self.caught.is_some() {
            return self.tick_catch(cx);
        }
        let tries = self.children.len() - 1;
        while self.current < tries {
            match self.children[self.current].tick(cx) {
                Status::Running => return Status::Running,
                Status::Failure => {
                    let failure = cx
                        .failure
                        .clone()
                        .unwrap_or_else(|| Failure::new("Failed", "TryCatch: a try child failed"));
                    reset_children(&mut self.children, cx);
                    self.current = 0;
                    self.caught = Some(failure);
                    return self.tick_catch(cx);
                }
                Status::Skipped | Status::Idle => {
                    self.skipped += 1;
                    self.current += 1;
                }
                Status::Success => self.current += 1,
            }
        }
        let all_skipped = self.skipped == tries;
        self.finish(cx);
        if all_skipped {
            Status::Skipped
        } else {
            Status::Success
        }
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        // A halt cannot fail: an unreadable catch_on_halt counts as false.
        let catch = self.catch_on_halt.get(&self.blackboard).unwrap_or(false);
        if catch && self.caught.is_none() {
            let last = self.children.len() - 1;
            for child in &mut self.children[..last] {
                child.halt(cx);
            }
            // The cleanup's own outcome must not become the reason of
            // whatever is halting this node.
            let reason = cx.failure.take();
            if self.children[last].tick(cx) == Status::Running {
                self.children[last].halt(cx);
            }
            cx.failure = reason;
        }
        self.finish(cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::{Failure, Status};

use super::one_child;

/// Returns `Success` whenever the child finishes; `Running` and `Skipped` pass through.
pub struct ForceSuccess {
    child: TreeNode,
}

impl ForceSuccess {
    pub fn new(child: TreeNode) -> Self {
        ForceSuccess { child }
    }
}

impl Behavior for ForceSuccess {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.child.tick(cx) {
            Status::Success | Status::Failure => {
                self.child.halt(cx);
                Status::Success
            }
            other => other,
        }
    }

    one_child!();
}

/// Returns `Failure` whenever the child finishes; `Running` and `Skipped` pass through.
pub struct ForceFailure {
    child: TreeNode,
}

impl ForceFailure {
    pub fn new(child: TreeNode) -> Self {
        ForceFailure { child }
    }
}

impl Behavior for ForceFailure {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.child.tick(cx) {
            Status::Success => {
                self.child.halt(cx);
                cx.fail(Failure::new(
                    "ForcedFailure",
                    format!("'{}' succeeded under ForceFailure", self.child.info().name),
                ))
            }
            Status::Failure => {
                self.child.halt(cx);
                Status::Failure
            }
            other => other,
        }
    }

    one_child!();
}

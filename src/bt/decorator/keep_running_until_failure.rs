use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::one_child;

/// Returns `Running` while the child succeeds (resetting it so it starts
/// again on the next tick) and `Failure` when it fails.
pub struct KeepRunningUntilFailure {
    child: TreeNode,
}

impl KeepRunningUntilFailure {
    pub fn new(child: TreeNode) -> Self {
        KeepRunningUntilFailure { child }
    }
}

impl Behavior for KeepRunningUntilFailure {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.child.tick(cx) {
            Status::Failure => {
                self.child.halt(cx);
                Status::Failure
            }
            Status::Success => {
                self.child.halt(cx);
                Status::Running
            }
            other => other,
        }
    }

    one_child!();
}

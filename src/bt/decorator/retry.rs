use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::Status;

use super::one_child;

/// Ticks the child again after each failure, up to `num_attempts` times in
/// all (-1: forever).
///
/// - `Success` resets the count and returns `Success`.
/// - `Failure` counts an attempt; with attempts left the child is reset and
///   ticked again: in the same tick if it had been running, else on the next
///   tick (returning `Running` and asking for an immediate wake-up, as
///   BehaviorTree.CPP does, so an instantly failing child cannot spin inside
///   one tick). No attempts left: `Failure` with the child's last reason.
/// - `Skipped` returns `Skipped`; `Running` returns `Running`.
pub struct RetryUntilSuccessful {
    child: TreeNode,
    num_attempts: Param<i64>,
    blackboard: Arc<Blackboard>,
    tries: i64,
}

impl RetryUntilSuccessful {
    pub fn new(child: TreeNode, num_attempts: Param<i64>, blackboard: Arc<Blackboard>) -> Self {
        RetryUntilSuccessful {
            child,
            num_attempts,
            blackboard,
            tries: 0,
        }
    }
}

impl Behavior for RetryUntilSuccessful {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let max = match self.num_attempts.get(&self.blackboard) {
            Ok(v) => v,
            Err(e) => return cx.fail(e),
        };
        let mut do_loop = max == -1 || self.tries < max;
        while do_loop {
            let before = self.child.status();
            match self.child.tick(cx) {
                Status::Success => {
                    self.tries = 0;
                    self.child.halt(cx);
                    return Status::Success;
                }
                Status::Failure => {
                    self.tries += 1;
                    do_loop = max == -1 || self.tries < max;
                    self.child.halt(cx);
                    if before == Status::Idle && do_loop {
                        cx.request_wake_now();
                        return Status::Running;
                    }
                }
                Status::Running => return Status::Running,
                Status::Skipped | Status::Idle => {
                    self.child.halt(cx);
                    return Status::Skipped;
                }
            }
        }
        self.tries = 0;
        Status::Failure
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.tries = 0;
        self.child.halt(cx);
    }

    one_child!();
}

use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::Status;

use super::one_child;

/// Ticks the child until it has succeeded `num_cycles` times (-1: forever).
///
/// - `Success` counts a cycle; with cycles left the child is reset and ticked
///   again: in the same tick if it had been running, else on the next tick
///   (returning `Running` with an immediate wake-up, as BehaviorTree.CPP does).
///   All cycles done: `Success`.
/// - `Failure` resets the count and returns `Failure`.
/// - `Skipped` returns `Skipped` (the count is kept); `Running` returns `Running`.
pub struct Repeat {
    child: TreeNode,
    num_cycles: Param<i64>,
    blackboard: Arc<Blackboard>,
    cycles: i64,
}

impl Repeat {
    pub fn new(child: TreeNode, num_cycles: Param<i64>, blackboard: Arc<Blackboard>) -> Self {
        Repeat {
            child,
            num_cycles,
            blackboard,
            cycles: 0,
        }
    }
}

impl Behavior for Repeat {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let max = match self.num_cycles.get(&self.blackboard) {
            Ok(v) => v,
            Err(e) => return cx.fail(e),
        };
        let mut do_loop = max == -1 || self.cycles < max;
        while do_loop {
            let before = self.child.status();
            match self.child.tick(cx) {
                Status::Success => {
                    self.cycles += 1;
                    do_loop = max == -1 || self.cycles < max;
                    self.child.halt(cx);
                    if before == Status::Idle && do_loop {
                        cx.request_wake_now();
                        return Status::Running;
                    }
                }
                Status::Failure => {
                    self.cycles = 0;
                    self.child.halt(cx);
                    return Status::Failure;
                }
                Status::Running => return Status::Running,
                Status::Skipped | Status::Idle => {
                    self.child.halt(cx);
                    return Status::Skipped;
                }
            }
        }
        self.cycles = 0;
        Status::Success
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.cycles = 0;
        self.child.halt(cx);
    }

    one_child!();
}

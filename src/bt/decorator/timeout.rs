use std::sync::Arc;
use std::time::Duration;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::{Failure, Status};

use super::one_child;

/// Fails with `Timeout` if the child is still running `msec` milliseconds
/// (tree clock) after this node started; the child is halted first.
/// Otherwise the child's status is returned. `msec <= 0` never times out.
pub struct Timeout {
    child: TreeNode,
    msec: Param<i64>,
    blackboard: Arc<Blackboard>,
    started: bool,
    deadline: Option<Duration>,
}

impl Timeout {
    pub fn new(child: TreeNode, msec: Param<i64>, blackboard: Arc<Blackboard>) -> Self {
        Timeout {
            child,
            msec,
            blackboard,
            started: false,
            deadline: None,
        }
    }
}

impl Behavior for Timeout {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.started {
            let msec = match self.msec.get(&self.blackboard) {
                Ok(v) => v,
                Err(e) => return cx.fail(e),
            };
            self.started = true;
            self.deadline = (msec > 0).then(|| cx.now + Duration::from_millis(msec as u64));
        }
        if let Some(deadline) = self.deadline {
            if cx.now >= deadline && self.child.status() == Status::Running {
                self.child.halt(cx);
                self.started = false;
                return cx.fail(Failure::new(
                    "Timeout",
                    format!("'{}' did not finish in time", self.child.info().name),
                ));
            }
        }
        let status = self.child.tick(cx);
        if status == Status::Running {
            if let Some(deadline) = self.deadline {
                cx.request_wake_at(deadline);
            }
        } else {
            self.child.halt(cx);
            self.started = false;
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.started = false;
        self.child.halt(cx);
    }

    one_child!();
}

use std::sync::Arc;
use std::time::Duration;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::Status;

use super::one_child;

/// Waits `delay_msec` milliseconds (tree clock), returning `Running`, then
/// ticks the child and returns its status; the wait starts again after the
/// child finishes.
pub struct Delay {
    child: TreeNode,
    delay_msec: Param<i64>,
    blackboard: Arc<Blackboard>,
    until: Option<Duration>,
}

impl Delay {
    pub fn new(child: TreeNode, delay_msec: Param<i64>, blackboard: Arc<Blackboard>) -> Self {
        Delay {
            child,
            delay_msec,
            blackboard,
            until: None,
        }
    }
}

impl Behavior for Delay {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let until = match self.until {
            Some(u) => u,
            None => {
                let msec = match self.delay_msec.get(&self.blackboard) {
                    Ok(v) => v.max(0) as u64,
                    Err(e) => return cx.fail(e),
                };
                let u = cx.now + Duration::from_millis(msec);
                self.until = Some(u);
                u
            }
        };
        if cx.now < until {
            cx.request_wake_at(until);
            return Status::Running;
        }
        let status = self.child.tick(cx);
        if status != Status::Running {
            self.child.halt(cx);
            self.until = None;
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.until = None;
        self.child.halt(cx);
    }

    one_child!();
}

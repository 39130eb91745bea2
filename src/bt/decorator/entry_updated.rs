use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::one_child;

/// `SkipUnlessUpdated` and `WaitValueUpdate` (`entry: key`): tick the child
/// only when the entry was written since the node last looked, else return
/// `Skipped` or `Running`. One behaviour, as in BehaviorTree.CPP, where both
/// are one class told which status to return. A running child is ticked on
/// without looking again.
pub struct EntryUpdated {
    child: TreeNode,
    key: String,
    seen: u64,
    if_not_updated: Status,
    child_running: bool,
    blackboard: Arc<Blackboard>,
}

impl EntryUpdated {
    pub fn new(
        child: TreeNode,
        key: String,
        if_not_updated: Status,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        EntryUpdated {
            child,
            key,
            seen: 0,
            if_not_updated,
            child_running: false,
            blackboard,
        }
    }
}

impl Behavior for EntryUpdated {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.child_running {
            let updated = match self.blackboard.sequence(&self.key) {
                Some(now) => std::mem::replace(&mut self.seen, now) != now,
                None => false,
            };
            if !updated {
                return self.if_not_updated;
            }
        }
        let status = self.child.tick(cx);
        self.child_running = status == Status::Running;
        if status.is_completed() {
            self.child.halt(cx);
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.child_running = false;
        self.child.halt(cx);
    }

    one_child!();
}

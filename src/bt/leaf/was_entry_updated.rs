use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::status::{Failure, Status};

/// `WasEntryUpdated: {entry: key}` succeeds when the entry was written since
/// this node last looked (BehaviorTree.CPP compares the entry's
/// `sequence_id`), and fails with `ConditionFalse` when it was not, or does
/// not exist. An entry created empty by the build counts as not written.
pub struct WasEntryUpdated {
    key: String,
    seen: u64,
    blackboard: Arc<Blackboard>,
}

impl WasEntryUpdated {
    pub fn new(key: String, blackboard: Arc<Blackboard>) -> Self {
        WasEntryUpdated {
            key,
            seen: 0,
            blackboard,
        }
    }
}

impl Behavior for WasEntryUpdated {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let updated = match self.blackboard.sequence(&self.key) {
            Some(now) => std::mem::replace(&mut self.seen, now) != now,
            None => false,
        };
        if updated {
            Status::Success
        } else {
            cx.fail(Failure::new(
                "ConditionFalse",
                format!("entry '{}' was not updated", self.key),
            ))
        }
    }
}

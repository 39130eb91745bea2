use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::status::Status;

/// Removes the entry named by `key` (`{key}` or a plain name) and returns `Success`, whether
/// or not it existed (BehaviorTree.CPP's `UnsetBlackboard`). A later read sees it unset, and
/// a later write creates it again with a new type.
pub struct UnsetBlackboard {
    key: String,
    blackboard: Arc<Blackboard>,
}

impl UnsetBlackboard {
    pub fn new(key: String, blackboard: Arc<Blackboard>) -> Self {
        UnsetBlackboard { key, blackboard }
    }
}

impl Behavior for UnsetBlackboard {
    fn tick(&mut self, _cx: &mut TickContext<'_>) -> Status {
        self.blackboard.remove(&self.key);
        Status::Success
    }
}

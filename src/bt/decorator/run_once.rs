use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::{Failure, Status};

use super::one_child;

/// Ticks the child until it finishes once; after that returns `Skipped`
/// (`then_skip: true`, the default) or the child's final status again.
pub struct RunOnce {
    child: TreeNode,
    then_skip: bool,
    result: Option<(Status, Option<Failure>)>,
}

impl RunOnce {
    pub fn new(child: TreeNode, then_skip: bool) -> Self {
        RunOnce {
            child,
            then_skip,
            result: None,
        }
    }
}

impl Behavior for RunOnce {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if let Some((status, reason)) = &self.result {
            if self.then_skip {
                return Status::Skipped;
            }
            if *status == Status::Failure {
                cx.failure = reason.clone();
            }
            return *status;
        }
        let status = self.child.tick(cx);
        if status.is_completed() {
            let reason = (status == Status::Failure)
                .then(|| cx.failure.clone())
                .flatten();
            self.result = Some((status, reason));
            self.child.halt(cx);
        }
        status
    }

    one_child!();
}

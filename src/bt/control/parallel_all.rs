use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::{Failure, Status};

use super::{reset_children, threshold};

/// Ticks all unfinished children every tick until every child has finished.
///
/// Parameter `max_failures` (default 1; negative counts from the end). Then
/// returns `Failure` if at least `max_failures` children failed, else
/// `Success`; `Skipped` if every child was skipped; `Running` before that.
pub struct ParallelAll {
    children: Vec<TreeNode>,
    max_failures: Param<i64>,
    blackboard: Arc<Blackboard>,
    done: Vec<bool>,
    failures: usize,
    first_failure: Option<Failure>,
}

impl ParallelAll {
    pub fn new(
        children: Vec<TreeNode>,
        max_failures: Param<i64>,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        let n = children.len();
        ParallelAll {
            children,
            max_failures,
            blackboard,
            done: vec![false; n],
            failures: 0,
            first_failure: None,
        }
    }

    fn clear(&mut self) {
        self.done.iter_mut().for_each(|d| *d = false);
        self.failures = 0;
        self.first_failure = None;
    }
}

impl Behavior for ParallelAll {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let n = self.children.len();
        let max_failures = match self.max_failures.get(&self.blackboard) {
            Ok(v) => threshold(v, n),
            Err(e) => return cx.fail(e),
        };
        let mut skipped = 0;
        for i in 0..n {
            if self.done[i] {
                continue;
            }
            match self.children[i].tick(cx) {
                Status::Skipped => skipped += 1,
                Status::Success => self.done[i] = true,
                Status::Failure => {
                    self.done[i] = true;
                    self.failures += 1;
                    if self.first_failure.is_none() {
                        self.first_failure = cx.failure.clone();
                    }
                }
                Status::Running | Status::Idle => {}
            }
        }
        if skipped == n {
            return Status::Skipped;
        }
        let finished = self.done.iter().filter(|d| **d).count();
        if skipped + finished < n {
            return Status::Running;
        }
        reset_children(&mut self.children, cx);
        let failed = self.failures >= max_failures;
        let reason = self.first_failure.take();
        self.clear();
        if failed {
            cx.failure = reason;
            Status::Failure
        } else {
            Status::Success
        }
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.clear();
        reset_children(&mut self.children, cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

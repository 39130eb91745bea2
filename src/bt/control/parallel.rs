use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::Param;
use crate::bt::status::{Failure, Status};

use super::{reset_children, threshold};

/// Ticks all unfinished children every tick.
///
/// Parameters (BehaviorTree.CPP v4): `success_count` (default -1, all) and
/// `failure_count` (default 1); a negative count means "all but n-1".
/// - `Success` once `success_count` children succeeded (with a negative
///   count, skipped children count as successes);
/// - `Failure` once `failure_count` children failed, or when too few are left
///   to reach `success_count`;
/// - otherwise `Running` (`Skipped` if every child was skipped).
///
/// Finishing halts the children still running. Children that finished are not
/// ticked again until the node finishes.
pub struct Parallel {
    children: Vec<TreeNode>,
    success_count: Param<i64>,
    failure_count: Param<i64>,
    blackboard: Arc<Blackboard>,
    done: Vec<bool>,
    successes: usize,
    failures: usize,
}

impl Parallel {
    pub fn new(
        children: Vec<TreeNode>,
        success_count: Param<i64>,
        failure_count: Param<i64>,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        let n = children.len();
        Parallel {
            children,
            success_count,
            failure_count,
            blackboard,
            done: vec![false; n],
            successes: 0,
            failures: 0,
        }
    }

    fn clear(&mut self) {
        self.done.iter_mut().for_each(|d| *d = false);
        self.successes = 0;
        self.failures = 0;
    }

    fn finish(&mut self, cx: &mut TickContext<'_>, status: Status) -> Status {
        self.clear();
        reset_children(&mut self.children, cx);
        status
    }
}

impl Behavior for Parallel {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let n = self.children.len();
        let (success_param, failure_param) = match (
            self.success_count.get(&self.blackboard),
            self.failure_count.get(&self.blackboard),
        ) {
            (Ok(s), Ok(f)) => (s, f),
            (Err(e), _) | (_, Err(e)) => {
                self.finish(cx, Status::Failure);
                return cx.fail(e);
            }
        };
        let need_success = threshold(success_param, n);
        let need_failure = threshold(failure_param, n);
        if need_success > n || need_failure > n {
            let e = Failure::new(
                "InvalidParameter",
                format!(
                    "Parallel with {n} children cannot reach success_count {success_param} or failure_count {failure_param}"
                ),
            );
            self.finish(cx, Status::Failure);
            return cx.fail(e);
        }
        let mut skipped = 0;
        for i in 0..n {
            if !self.done[i] {
                match self.children[i].tick(cx) {
                    Status::Skipped => skipped += 1,
                    Status::Success => {
                        self.done[i] = true;
                        self.successes += 1;
                    }
                    Status::Failure => {
                        self.done[i] = true;
                        self.failures += 1;
                    }
                    Status::Running | Status::Idle => {}
                }
            }
            if self.successes >= need_success
                || (success_param < 0 && self.successes + skipped >= need_success)
            {
                return self.finish(cx, Status::Success);
            }
            if n - self.failures < need_success || self.failures == need_failure {
                return self.finish(cx, Status::Failure);
            }
        }
        if skipped == n {
            Status::Skipped
        } else {
            Status::Running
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

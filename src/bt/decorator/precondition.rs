use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::StatusParam;
use crate::bt::script::{Enums, Script};
use crate::bt::status::{Failure, Status};

use super::one_child;

/// `Precondition: {if: "script", else: FAILURE, child: ...}`: ticks the
/// child only when `if` is true, else returns `else` (`FAILURE` by default,
/// with reason `ConditionFalse`).
///
/// The condition is checked when the child is not running: once the child
/// has started it is ticked to the end without checking again. A script
/// error fails with `ScriptError`. After a halt or a skipped child the
/// condition is checked again (BehaviorTree.CPP 4.10 forgets to and goes
/// on ticking the child unchecked).
pub struct Precondition {
    child: TreeNode,
    condition: Script,
    otherwise: StatusParam,
    blackboard: Arc<Blackboard>,
    enums: Arc<Enums>,
    child_running: bool,
}

impl Precondition {
    pub fn new(
        child: TreeNode,
        condition: Script,
        otherwise: StatusParam,
        blackboard: Arc<Blackboard>,
        enums: Arc<Enums>,
    ) -> Self {
        Precondition {
            child,
            condition,
            otherwise,
            blackboard,
            enums,
            child_running: false,
        }
    }
}

impl Behavior for Precondition {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.child_running {
            match self.condition.test(&self.blackboard, &self.enums) {
                Ok(true) => {}
                Ok(false) => {
                    return match self.otherwise.get(&self.blackboard) {
                        Ok(Status::Failure) => cx.fail(Failure::new(
                            "ConditionFalse",
                            format!("Precondition '{}' is false", self.condition.source),
                        )),
                        Ok(status) => status,
                        Err(e) => cx.fail(e),
                    }
                }
                Err(e) => {
                    return cx.fail(Failure::new(
                        "ScriptError",
                        format!("'{}': {e}", self.condition.source),
                    ))
                }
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

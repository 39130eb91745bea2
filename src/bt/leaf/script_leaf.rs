use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::script::{Enums, Script};
use crate::bt::status::{Failure, Status};

/// `Script: {code: "..."}` runs its statements and succeeds; a run-time
/// error (type error, undefined entry) fails with `ScriptError`.
pub struct ScriptLeaf {
    script: Script,
    blackboard: Arc<Blackboard>,
    enums: Arc<Enums>,
}

impl ScriptLeaf {
    pub fn new(script: Script, blackboard: Arc<Blackboard>, enums: Arc<Enums>) -> Self {
        ScriptLeaf {
            script,
            blackboard,
            enums,
        }
    }
}

impl Behavior for ScriptLeaf {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.script.run(&self.blackboard, &self.enums) {
            Ok(_) => Status::Success,
            Err(e) => cx.fail(Failure::new(
                "ScriptError",
                format!("'{}': {e}", self.script.source),
            )),
        }
    }
}

/// `ScriptCondition: {code: "..."}` succeeds when the expression is true and
/// fails with `ConditionFalse` when it is false.
pub struct ScriptCondition {
    script: Script,
    blackboard: Arc<Blackboard>,
    enums: Arc<Enums>,
}

impl ScriptCondition {
    pub fn new(script: Script, blackboard: Arc<Blackboard>, enums: Arc<Enums>) -> Self {
        ScriptCondition {
            script,
            blackboard,
            enums,
        }
    }
}

impl Behavior for ScriptCondition {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.script.test(&self.blackboard, &self.enums) {
            Ok(true) => Status::Success,
            Ok(false) => cx.fail(Failure::new(
                "ConditionFalse",
                format!("'{}' is false", self.script.source),
            )),
            Err(e) => cx.fail(Failure::new(
                "ScriptError",
                format!("'{}': {e}", self.script.source),
            )),
        }
    }
}

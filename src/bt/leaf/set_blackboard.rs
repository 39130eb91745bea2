use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext};
use crate::bt::ports::PortValue;
use crate::bt::status::{Failure, Status};

/// Writes `value` (a literal, or `{key}` to copy another entry) to the entry
/// named by `output_key` (`{key}` or a plain name) and returns `Success`.
pub struct SetBlackboard {
    key: String,
    value: PortValue,
    blackboard: Arc<Blackboard>,
}

impl SetBlackboard {
    pub fn new(key: String, value: PortValue, blackboard: Arc<Blackboard>) -> Self {
        SetBlackboard {
            key,
            value,
            blackboard,
        }
    }
}

impl Behavior for SetBlackboard {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let value = match &self.value {
            PortValue::Literal(v) => v.clone(),
            PortValue::Entry(source) => match self.blackboard.get(source) {
                Some(v) => v,
                None => {
                    return cx.fail(Failure::new(
                        "MissingInput",
                        format!("SetBlackboard: entry '{source}' is not set"),
                    ))
                }
            },
        };
        match self.blackboard.set(&self.key, value) {
            Ok(()) => Status::Success,
            Err(e) => cx.fail(Failure::new("PortType", format!("SetBlackboard: {e}"))),
        }
    }
}

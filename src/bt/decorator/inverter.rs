use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::{Failure, Status};

use super::one_child;

/// Swaps the child's `Success` and `Failure`; `Running` and `Skipped` pass through.
pub struct Inverter {
    child: TreeNode,
}

impl Inverter {
    pub fn new(child: TreeNode) -> Self {
        Inverter { child }
    }
}

impl Behavior for Inverter {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        match self.child.tick(cx) {
            Status::Success => {
                self.child.halt(cx);
                cx.fail(Failure::new(
                    "Inverted",
                    format!("'{}' succeeded under an Inverter", self.child.info().name),
                ))
            }
            Status::Failure => {
                self.child.halt(cx);
                Status::Success
            }
            other => other,
        }
    }

    one_child!();
}

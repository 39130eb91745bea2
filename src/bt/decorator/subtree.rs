use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::one_child;

/// An instance of another tree, with its own blackboard scope. Its status
/// is its root's status.
pub struct SubTree {
    child: TreeNode,
}

impl SubTree {
    pub fn new(child: TreeNode) -> Self {
        SubTree { child }
    }
}

impl Behavior for SubTree {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let status = self.child.tick(cx);
        if status != Status::Running {
            self.child.halt(cx);
        }
        status
    }

    one_child!();
}

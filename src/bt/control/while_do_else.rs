use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// `WhileDoElse: [condition, do, else?]`, a reactive if-then-else.
///
/// The condition is ticked on every tick. While it succeeds the second child
/// is ticked (halting the third if it was running); while it fails the third
/// is ticked (halting the second), or with two children the node fails. A
/// `Running` condition returns `Running`. When the ticked branch finishes, all
/// children are reset and its status is returned.
pub struct WhileDoElse {
    children: Vec<TreeNode>,
}

impl WhileDoElse {
    pub fn new(children: Vec<TreeNode>) -> Self {
        WhileDoElse { children }
    }
}

impl Behavior for WhileDoElse {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let has_else = self.children.len() == 3;
        let status = match self.children[0].tick(cx) {
            Status::Running => return Status::Running,
            Status::Success => {
                if has_else {
                    self.children[2].halt(cx);
                }
                self.children[1].tick(cx)
            }
            Status::Failure if has_else => {
                self.children[1].halt(cx);
                self.children[2].tick(cx)
            }
            other => other,
        };
        if status != Status::Running {
            reset_children(&mut self.children, cx);
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        reset_children(&mut self.children, cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

#[cfg(test)]
mod tests {
    use crate::bt::tests::errors;
    use crate::bt::Registry;

    /// BehaviorTree.CPP throws on the first tick (tests/gtest_while_do_else.cpp,
    /// WhileDoElseTest.InvalidChildCount_One and _Four); jamb refuses the tree at load.
    #[test]
    fn one_or_four_children_are_load_errors() {
        let r = Registry::with_builtins();
        for (children, n) in [
            ("[AlwaysSuccess]", 1),
            (
                "[AlwaysSuccess, AlwaysSuccess, AlwaysFailure, AlwaysSuccess]",
                4,
            ),
        ] {
            let text = errors(
                &format!("trees: {{ M: {{ root: {{ WhileDoElse: {children} }} }} }}"),
                &r,
            );
            assert!(
                text.contains(&format!("needs 2 to 3 children, has {n}")),
                "{text}"
            );
        }
    }
}

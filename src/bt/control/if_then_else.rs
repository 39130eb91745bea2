use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::status::Status;

use super::reset_children;

/// `IfThenElse: [condition, then, else?]` with two or three children.
///
/// The condition is ticked until it finishes; on `Success` the second child
/// runs, on `Failure` the third (or, with only two children, the node fails).
/// The chosen branch is ticked until it finishes and its status is returned.
/// The condition is not re-checked while the branch runs.
pub struct IfThenElse {
    children: Vec<TreeNode>,
    branch: usize,
}

impl IfThenElse {
    pub fn new(children: Vec<TreeNode>) -> Self {
        IfThenElse {
            children,
            branch: 0,
        }
    }
}

impl Behavior for IfThenElse {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if self.branch == 0 {
            match self.children[0].tick(cx) {
                Status::Running => return Status::Running,
                Status::Success => self.branch = 1,
                Status::Failure if self.children.len() == 3 => self.branch = 2,
                other => {
                    reset_children(&mut self.children, cx);
                    return other;
                }
            }
        }
        let status = self.children[self.branch].tick(cx);
        if status != Status::Running {
            reset_children(&mut self.children, cx);
            self.branch = 0;
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        reset_children(&mut self.children, cx);
        self.branch = 0;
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

    /// BehaviorTree.CPP throws on the first tick (tests/gtest_if_then_else.cpp,
    /// IfThenElseTest.InvalidChildCount_One and _Four); jamb refuses the tree at load.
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
                &format!("trees: {{ M: {{ root: {{ IfThenElse: {children} }} }} }}"),
                &r,
            );
            assert!(
                text.contains(&format!("needs 2 to 3 children, has {n}")),
                "{text}"
            );
        }
    }
}

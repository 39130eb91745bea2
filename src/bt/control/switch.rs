use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::ports::{PortValue, Value};
use crate::bt::status::Status;

use super::case_match::CaseValue;
use super::reset_children;

/// `SwitchN` (N = 2..6): `variable`, `case_1` .. `case_N`, and N + 1
/// children, one per case and the default last.
///
/// Every tick the variable is compared with the cases in order (see
/// [`CaseValue::matches`]); the first match's child is ticked, or the
/// default when none matches or the variable is unset (an unset case
/// matches nothing).
/// When the match changes while another child runs, that child is halted
/// first. The child's status is returned; when it finishes all children
/// are reset. A skipped child makes the switch skipped.
pub struct Switch {
    children: Vec<TreeNode>,
    variable: PortValue,
    cases: Vec<Option<PortValue>>,
    blackboard: Arc<Blackboard>,
    running: Option<usize>,
}

impl Switch {
    /// `cases[i]` is `case_{i+1}`, `None` when the tree does not give it.
    pub fn new(
        children: Vec<TreeNode>,
        variable: PortValue,
        cases: Vec<Option<PortValue>>,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        Switch {
            children,
            variable,
            cases,
            blackboard,
            running: None,
        }
    }

    fn read(&self, port: &PortValue) -> Option<CaseValue> {
        match port {
            PortValue::Literal(Value::String(text)) => Some(CaseValue::text(text)),
            PortValue::Literal(value) => CaseValue::of(value),
            PortValue::Entry(key) => CaseValue::of(&self.blackboard.get(key)?),
        }
    }

    /// The child to tick now: the first matching case, else the default.
    fn selected(&self) -> usize {
        let default = self.cases.len();
        let Some(variable) = self.read(&self.variable) else {
            return default;
        };
        self.cases
            .iter()
            .position(|case| {
                case.as_ref()
                    .and_then(|c| self.read(c))
                    .is_some_and(|c| variable.matches(&c))
            })
            .unwrap_or(default)
    }
}

impl Behavior for Switch {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let selected = self.selected();
        if let Some(running) = self.running.filter(|r| *r != selected) {
            self.children[running].halt(cx);
        }
        let status = self.children[selected].tick(cx);
        match status {
            Status::Running => self.running = Some(selected),
            Status::Skipped => self.running = None,
            _ => {
                reset_children(&mut self.children, cx);
                self.running = None;
            }
        }
        status
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.running = None;
        reset_children(&mut self.children, cx);
    }

    fn children(&self) -> &[TreeNode] {
        &self.children
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut self.children
    }
}

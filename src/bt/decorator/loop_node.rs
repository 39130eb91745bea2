use std::collections::VecDeque;
use std::sync::Arc;

use crate::bt::blackboard::Blackboard;
use crate::bt::node::{Behavior, TickContext, TreeNode};
use crate::bt::param::StatusParam;
use crate::bt::ports::{PortValue, Value};
use crate::bt::status::{Failure, Status};

use super::one_child;
use super::queue::Element;

/// Where a loop's queue comes from.
pub enum QueueSource {
    /// Written in the tree, read at load time.
    Literal(VecDeque<Value>),
    /// A blackboard entry (a list, or text like `1;2;3`), read when the loop
    /// starts.
    Entry(String),
}

/// `LoopInt`, `LoopDouble`, `LoopString`, `LoopBool`: pops one element of
/// `queue` per tick into the output `value` and ticks the child with it.
///
/// - The child is ticked once per element: its `Success` (or `Skipped`)
///   returns `Running` and the next tick pops the next element; `Running`
///   returns `Running` (nothing is popped until the child finishes);
///   `Failure` fails the loop.
/// - With no element left (or none at all) the loop returns `if_empty`
///   (`SUCCESS` by default; `FAILURE` fails with reason `QueueEmpty`).
/// - A queue from an entry is copied when the loop starts, as
///   BehaviorTree.CPP does with a `std::vector`: the entry itself is left
///   as it is (jamb has no shared queue to pop in place).
pub struct Loop {
    child: TreeNode,
    element: Element,
    source: QueueSource,
    value: Option<String>,
    if_empty: StatusParam,
    blackboard: Arc<Blackboard>,
    /// The elements left, while the loop runs.
    queue: Option<VecDeque<Value>>,
    child_running: bool,
}

impl Loop {
    pub fn new(
        child: TreeNode,
        element: Element,
        source: QueueSource,
        value: Option<&PortValue>,
        if_empty: StatusParam,
        blackboard: Arc<Blackboard>,
    ) -> Self {
        let value = match value {
            Some(PortValue::Entry(key)) => Some(key.clone()),
            _ => None,
        };
        Loop {
            child,
            element,
            source,
            value,
            if_empty,
            blackboard,
            queue: None,
            child_running: false,
        }
    }

    /// The queue at the start of a run.
    fn load(&self) -> Result<VecDeque<Value>, Failure> {
        match &self.source {
            QueueSource::Literal(queue) => Ok(queue.clone()),
            QueueSource::Entry(key) => match self.blackboard.get(key) {
                None => Ok(VecDeque::new()),
                Some(value) => self.element.queue(&value).map_err(|e| {
                    Failure::new("PortType", format!("port 'queue' (entry '{key}'): {e}"))
                }),
            },
        }
    }

    fn empty(&mut self, cx: &mut TickContext<'_>) -> Status {
        self.queue = None;
        match self.if_empty.get(&self.blackboard) {
            Ok(Status::Failure) => cx.fail(Failure::new("QueueEmpty", "the loop's queue is empty")),
            Ok(status) => status,
            Err(e) => cx.fail(e),
        }
    }
}

impl Behavior for Loop {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if !self.child_running {
            let queue = match self.queue.take() {
                Some(queue) => queue,
                None => match self.load() {
                    Ok(queue) => queue,
                    Err(e) => return cx.fail(e),
                },
            };
            let queue = self.queue.insert(queue);
            let Some(next) = queue.pop_front() else {
                return self.empty(cx);
            };
            if let Some(key) = &self.value {
                if let Err(e) = self.blackboard.set(key, next) {
                    self.queue = None;
                    return cx.fail(Failure::new("PortType", format!("port 'value': {e}")));
                }
            }
        }
        let status = self.child.tick(cx);
        self.child_running = status == Status::Running;
        if status.is_completed() {
            self.child.halt(cx);
        }
        if status == Status::Failure {
            self.queue = None;
            return Status::Failure;
        }
        Status::Running
    }

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        self.queue = None;
        self.child_running = false;
        self.child.halt(cx);
    }

    one_child!();
}

//! Tree nodes: the [`Behavior`] each kind implements, the [`TreeNode`] that
//! wraps it with its status and trace, and the [`TickContext`] a tick gets.

use std::sync::Arc;
use std::task::Waker;
use std::time::Duration;

use super::blackboard::Blackboard;
use super::conditions::{Conditions, Pre};
use super::registry::Role;
use super::status::{Failure, Status};
use super::trace::{Observer, TraceEvent};

/// The blackboard entry where a failing node leaves its reason code, so a
/// tree can branch on it (`last_failure == GripperSlipped`).
pub const LAST_FAILURE_ENTRY: &str = "last_failure";

/// What every node knows about itself, shared with trace events.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NodeInfo {
    /// Index in depth-first order, unique within one tree instance.
    pub id: usize,
    /// Slash-separated instance names from the root, e.g. `OpenDoor/Sequence/ReachIK`.
    pub path: String,
    /// The node kind, e.g. `Sequence` or `ReachIK`.
    pub kind: String,
    /// The instance name: the `name:` written in the tree file, or the kind.
    pub name: String,
    /// True when the tree file named the node explicitly.
    pub named: bool,
    /// True for leaves (skills, conditions, actions, mocks).
    pub is_leaf: bool,
    /// Control, decorator, action, condition or subtree (for pictures).
    pub role: Role,
    /// `file:line:column` of the node in its tree file, when loaded from one.
    pub location: Option<String>,
}

/// The behaviour of one node kind.
///
/// `tick` runs the node once and returns its new status (never `Idle`).
/// `halt` is called only while the node is `Running`: it must stop the work
/// in progress, reset the node's own state and halt its running children.
pub trait Behavior: Send {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status;

    fn halt(&mut self, cx: &mut TickContext<'_>) {
        for child in self.children_mut() {
            child.halt(cx);
        }
    }

    fn children(&self) -> &[TreeNode] {
        &[]
    }

    fn children_mut(&mut self) -> &mut [TreeNode] {
        &mut []
    }
}

/// A node in a tree: its behaviour, its current status and its identity,
/// the scope it lives in and its pre/post conditions.
pub struct TreeNode {
    info: Arc<NodeInfo>,
    status: Status,
    last_failure: Option<Failure>,
    behavior: Box<dyn Behavior>,
    scope: Option<Arc<Blackboard>>,
    conditions: Option<Box<Conditions>>,
}

impl TreeNode {
    pub fn new(info: NodeInfo, behavior: Box<dyn Behavior>) -> Self {
        TreeNode {
            info: Arc::new(info),
            status: Status::Idle,
            last_failure: None,
            behavior,
            scope: None,
            conditions: None,
        }
    }

    /// The blackboard scope the node lives in; failures leave their reason
    /// code there under [`LAST_FAILURE_ENTRY`].
    pub fn with_scope(mut self, scope: Arc<Blackboard>) -> Self {
        self.scope = Some(scope);
        self
    }

    pub fn with_conditions(mut self, conditions: Conditions) -> Self {
        self.conditions = Some(Box::new(conditions));
        self
    }

    pub fn info(&self) -> &Arc<NodeInfo> {
        &self.info
    }

    pub fn status(&self) -> Status {
        self.status
    }

    /// The reason of this node's latest failure.
    pub fn last_failure(&self) -> Option<&Failure> {
        self.last_failure.as_ref()
    }

    pub fn children(&self) -> &[TreeNode] {
        self.behavior.children()
    }

    /// Ticks the node (after its pre-conditions), runs its post-conditions,
    /// records the status change and the failure reason.
    ///
    /// The reason of a failure is the one the deepest failing leaf gave during
    /// this tick (controls and decorators pass it up); a node that does not
    /// fail leaves the context's reason as it found it. A skipped node stays
    /// `Idle`, as in BehaviorTree.CPP, but reports `Skipped` to its parent.
    pub fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        let before = self.status;
        // Most ticks pass no reason in and get none back: only then is the
        // (large) reason moved aside and restored.
        let outer_reason = if cx.failure.is_some() {
            cx.failure.take()
        } else {
            None
        };
        let mut halted = false;
        let pre = self.conditions.as_ref().map(|c| c.pre(before));
        let mut status = match pre {
            None | Some(Ok(Pre::Tick)) => {
                if cx.observing() {
                    for o in cx.observers.iter_mut() {
                        o.on_node_tick(&self.info, before);
                    }
                }
                self.behavior.tick(cx)
            }
            Some(Ok(Pre::Return(status))) => {
                if status == Status::Failure {
                    cx.fail(Failure::new(
                        "FailureIf",
                        format!("{}: _failureIf is true", self.info.path),
                    ));
                }
                status
            }
            Some(Ok(Pre::HaltAndSkip)) => {
                self.halt_behavior(cx);
                halted = true;
                Status::Skipped
            }
            Some(Err(e)) => {
                if before == Status::Running {
                    self.halt_behavior(cx);
                    halted = true;
                }
                cx.fail(Failure::new(
                    "ScriptError",
                    format!("{}: {e}", self.info.path),
                ))
            }
        };
        if status == Status::Idle {
            cx.failure = Some(Failure::new(
                "InvalidStatus",
                format!("node '{}' returned idle from a tick", self.info.path),
            ));
            status = Status::Failure;
        }
        if let Some(conditions) = &self.conditions {
            if let Err(e) = conditions.post(status) {
                status = cx.fail(Failure::new(
                    "ScriptError",
                    format!("{}: {e}", self.info.path),
                ));
            }
        }
        let failed = status == Status::Failure;
        if failed {
            let reason = cx.failure.get_or_insert_with(|| {
                Failure::new("Failed", format!("{} failed", self.info.kind))
            });
            if let Some(scope) = &self.scope {
                // A tree that fixed `last_failure` to a non-text kind keeps
                // its own value there; the reason still travels up in `cx`.
                let _ = scope.set_text(LAST_FAILURE_ENTRY, &reason.code);
            }
            // The same reason tick after tick is kept, not copied again.
            if self.last_failure.as_ref() != Some(reason) {
                self.last_failure = Some(reason.clone());
            }
        } else if outer_reason.is_some() || cx.failure.is_some() {
            cx.failure = outer_reason;
        }
        if status != before && cx.observing() {
            let reason = if failed { cx.failure.clone() } else { None };
            cx.emit(&self.info, before, status, reason, halted);
        }
        self.status = if status == Status::Skipped {
            Status::Idle
        } else {
            status
        };
        status
    }

    fn halt_behavior(&mut self, cx: &mut TickContext<'_>) {
        self.behavior.halt(cx);
        if let Some(conditions) = &self.conditions {
            // A halt cannot fail; a broken `_onHalted` only loses its effect.
            let _ = conditions.halted();
        }
    }

    /// Halts the node if it is running (its running descendants first, then
    /// its `_onHalted`), then resets it to `Idle`.
    #[inline]
    pub fn halt(&mut self, cx: &mut TickContext<'_>) {
        let before = self.status;
        if before == Status::Running {
            self.halt_behavior(cx);
        }
        if before != Status::Idle {
            self.status = Status::Idle;
            if cx.observing() {
                cx.emit(
                    &self.info,
                    before,
                    Status::Idle,
                    None,
                    before == Status::Running,
                );
            }
        }
    }

    /// Visits this node and its descendants depth first, with their depth.
    pub fn visit(&self, depth: usize, f: &mut dyn FnMut(&TreeNode, usize)) {
        f(self, depth);
        for child in self.children() {
            child.visit(depth + 1, f);
        }
    }
}

/// Everything a tick needs from the tree: time, the waker for async leaves,
/// the failure reason being passed up, wake-up requests and the observers.
pub struct TickContext<'a> {
    /// The tree clock's time at the start of this root tick.
    pub now: Duration,
    /// The root tick number (1 for the first).
    pub tick: u64,
    /// The reason of the latest failure in this tick, passed to the parents.
    pub failure: Option<Failure>,
    waker: &'a Waker,
    wake_now: bool,
    wake_at: Option<Duration>,
    observers: &'a mut [Box<dyn Observer>],
}

impl<'a> TickContext<'a> {
    pub fn new(
        now: Duration,
        tick: u64,
        waker: &'a Waker,
        observers: &'a mut [Box<dyn Observer>],
    ) -> Self {
        TickContext {
            now,
            tick,
            failure: None,
            waker,
            wake_now: false,
            wake_at: None,
            observers,
        }
    }

    /// The waker async leaves poll their futures with.
    pub fn waker(&self) -> &Waker {
        self.waker
    }

    /// Asks for the next root tick to follow at once (BehaviorTree.CPP's
    /// `emitWakeUpSignal`), e.g. after a retry whose child failed immediately.
    pub fn request_wake_now(&mut self) {
        self.wake_now = true;
    }

    /// Asks for a root tick no later than `at` (a time on the tree clock).
    pub fn request_wake_at(&mut self, at: Duration) {
        self.wake_at = Some(self.wake_at.map_or(at, |w| w.min(at)));
    }

    pub fn wake_now_requested(&self) -> bool {
        self.wake_now
    }

    pub fn wake_at(&self) -> Option<Duration> {
        self.wake_at
    }

    /// Sets the failure reason a failing node reports.
    pub fn fail(&mut self, failure: Failure) -> Status {
        self.failure = Some(failure);
        Status::Failure
    }

    fn observing(&self) -> bool {
        !self.observers.is_empty()
    }

    fn emit(
        &mut self,
        node: &Arc<NodeInfo>,
        from: Status,
        to: Status,
        reason: Option<Failure>,
        halted: bool,
    ) {
        if !self.observing() {
            return;
        }
        let event = TraceEvent {
            tick: self.tick,
            time: self.now,
            node: node.clone(),
            from,
            to,
            reason,
            halted,
        };
        for o in self.observers.iter_mut() {
            o.on_event(&event);
        }
    }
}

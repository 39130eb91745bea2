use std::future::Future;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};

use crate::bt::blackboard::Blackboard;
use crate::bt::clock::Clock;
use crate::bt::node::{Behavior, NodeInfo, TickContext};
use crate::bt::status::{Failure, Status};

use super::context::{LeafContext, PortBindings};

/// `Ok(())` is `Success`; `Err(reason)` is `Failure` with that reason.
pub type LeafResult = Result<(), Failure>;

/// The work a skill does, owned by its leaf while it runs.
pub type LeafFuture = Pin<Box<dyn Future<Output = LeafResult> + Send + 'static>>;

/// An async leaf. `start` is called on a tick while the leaf is not running
/// and returns the work; the leaf is `Running` while the future is pending.
/// Halting drops the future (cancelling it) and then calls `on_halt`.
pub trait Skill: Send {
    fn start(&mut self, ctx: LeafContext) -> LeafFuture;

    /// Cleanup after a halt, e.g. commanding the robot to stop.
    fn on_halt(&mut self) {}
}

/// A skill made from a closure returning its future.
pub struct FnSkill<F>(pub F);

impl<F> Skill for FnSkill<F>
where
    F: FnMut(LeafContext) -> LeafFuture + Send,
{
    fn start(&mut self, ctx: LeafContext) -> LeafFuture {
        (self.0)(ctx)
    }
}

/// The node that runs a [`Skill`]: starts it, polls its future on every tick
/// with the tree's waker, and turns a panic into a `Panicked` failure.
pub struct SkillLeaf {
    skill: Box<dyn Skill>,
    future: Option<LeafFuture>,
    blackboard: Arc<Blackboard>,
    ports: Arc<PortBindings>,
    clock: Arc<dyn Clock>,
    node: Arc<NodeInfo>,
}

impl SkillLeaf {
    pub fn new(
        skill: Box<dyn Skill>,
        blackboard: Arc<Blackboard>,
        ports: PortBindings,
        clock: Arc<dyn Clock>,
        node: Arc<NodeInfo>,
    ) -> Self {
        SkillLeaf {
            skill,
            future: None,
            blackboard,
            ports: Arc::new(ports),
            clock,
            node,
        }
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

impl Behavior for SkillLeaf {
    fn tick(&mut self, cx: &mut TickContext<'_>) -> Status {
        if self.future.is_none() {
            let ctx = LeafContext::new(
                self.blackboard.clone(),
                self.ports.clone(),
                self.node.clone(),
                self.clock.clone(),
            );
            let skill = &mut self.skill;
            match catch_unwind(AssertUnwindSafe(|| skill.start(ctx))) {
                Ok(future) => self.future = Some(future),
                Err(payload) => {
                    return cx.fail(Failure::new(
                        "Panicked",
                        format!("{} panicked: {}", self.node.kind, panic_message(&*payload)),
                    ))
                }
            }
        }
        let Some(future) = self.future.as_mut() else {
            return Status::Failure;
        };
        let mut task_cx = Context::from_waker(cx.waker());
        let polled = catch_unwind(AssertUnwindSafe(|| future.as_mut().poll(&mut task_cx)));
        match polled {
            Ok(Poll::Pending) => Status::Running,
            Ok(Poll::Ready(result)) => {
                self.future = None;
                match result {
                    Ok(()) => Status::Success,
                    Err(failure) => cx.fail(failure),
                }
            }
            Err(payload) => {
                self.future = None;
                cx.fail(Failure::new(
                    "Panicked",
                    format!("{} panicked: {}", self.node.kind, panic_message(&*payload)),
                ))
            }
        }
    }

    fn halt(&mut self, _cx: &mut TickContext<'_>) {
        self.future = None;
        self.skill.on_halt();
    }
}

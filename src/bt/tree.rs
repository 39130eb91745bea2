//! A runnable tree instance: the root node, its blackboard, clock and observers.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::task::{Wake, Waker};
use std::time::Duration;

use tokio::sync::Notify;

use super::blackboard::Blackboard;
use super::clock::Clock;
use super::node::{TickContext, TreeNode};
use super::registry::Role;
use super::status::{Failure, Status};
use super::trace::Observer;

/// Wakes the run loop when a running leaf's future makes progress.
struct TreeWaker {
    woken: AtomicBool,
    notify: Notify,
}

impl Wake for TreeWaker {
    fn wake(self: Arc<Self>) {
        self.wake_by_ref();
    }

    fn wake_by_ref(self: &Arc<Self>) {
        self.woken.store(true, Ordering::SeqCst);
        self.notify.notify_one();
    }
}

/// One node of a tree's outline: enough to draw it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OutlineNode {
    pub id: usize,
    pub parent: Option<usize>,
    pub path: String,
    pub kind: String,
    pub name: String,
    pub is_leaf: bool,
    /// Absent from traces written before roles were recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub role: Option<Role>,
}

/// The most root ticks [`Tree::tick_once`] adds after the first for
/// wake-up requests, so a tree that yields forever cannot hold its caller.
pub const MAX_WAKE_RETICKS: u32 = 1000;

/// A tree ready to tick.
pub struct Tree {
    root: TreeNode,
    blackboard: Arc<Blackboard>,
    clock: Arc<dyn Clock>,
    observers: Vec<Box<dyn Observer>>,
    tick_count: u64,
    waker_state: Arc<TreeWaker>,
    waker: Waker,
    wake_now: bool,
    wake_at: Option<Duration>,
    period: Duration,
}

impl Tree {
    pub fn new(root: TreeNode, blackboard: Arc<Blackboard>, clock: Arc<dyn Clock>) -> Self {
        let waker_state = Arc::new(TreeWaker {
            woken: AtomicBool::new(false),
            notify: Notify::new(),
        });
        let waker = Waker::from(waker_state.clone());
        Tree {
            root,
            blackboard,
            clock,
            observers: Vec::new(),
            tick_count: 0,
            waker_state,
            waker,
            wake_now: false,
            wake_at: None,
            period: Duration::from_millis(20),
        }
    }

    pub fn root(&self) -> &TreeNode {
        &self.root
    }

    pub fn status(&self) -> Status {
        self.root.status()
    }

    pub fn blackboard(&self) -> &Arc<Blackboard> {
        &self.blackboard
    }

    pub fn clock(&self) -> &Arc<dyn Clock> {
        &self.clock
    }

    /// Root ticks so far.
    pub fn ticks(&self) -> u64 {
        self.tick_count
    }

    /// The reason the root failed, if it did.
    pub fn failure(&self) -> Option<&Failure> {
        (self.root.status() == Status::Failure)
            .then(|| self.root.last_failure())
            .flatten()
    }

    /// The longest `run` waits between ticks while nothing wakes it, so that
    /// reactive conditions are re-checked (default 20 ms).
    pub fn set_period(&mut self, period: Duration) {
        self.period = period.max(Duration::from_micros(100));
    }

    pub fn add_observer(&mut self, observer: Box<dyn Observer>) {
        self.observers.push(observer);
    }

    /// Ticks the root, then again at once for as long as it stays `Running`
    /// and a node asked for a wake-up during the tick (BehaviorTree.CPP's
    /// `tickOnce`): an async control that yielded after a child finished is
    /// resumed before the caller waits for the next period. Returns the
    /// status of the last root tick. A tree that asks for wake-ups without
    /// end gets back to its caller after [`MAX_WAKE_RETICKS`] re-ticks.
    pub fn tick_once(&mut self) -> Status {
        let mut status = self.tick_exactly_once();
        let mut reticks = 0;
        while status == Status::Running && self.wake_now && reticks < MAX_WAKE_RETICKS {
            status = self.tick_exactly_once();
            reticks += 1;
        }
        status
    }

    /// Ticks the root exactly once, even when a node asks to be woken at
    /// once (BehaviorTree.CPP's `tickExactlyOnce`), and returns its status.
    pub fn tick_exactly_once(&mut self) -> Status {
        self.tick_count += 1;
        self.waker_state.woken.store(false, Ordering::SeqCst);
        let mut cx = TickContext::new(
            self.clock.now(),
            self.tick_count,
            &self.waker,
            &mut self.observers,
        );
        let status = self.root.tick(&mut cx);
        self.wake_now = cx.wake_now_requested();
        self.wake_at = cx.wake_at();
        for o in self.observers.iter_mut() {
            o.on_root_tick(self.tick_count, status);
        }
        status
    }

    /// True when the last root tick asked for the next one at once.
    pub fn wake_now_requested(&self) -> bool {
        self.wake_now
    }

    /// Halts the whole tree (every running node, deepest first).
    pub fn halt(&mut self) {
        let mut cx = TickContext::new(
            self.clock.now(),
            self.tick_count,
            &self.waker,
            &mut self.observers,
        );
        self.root.halt(&mut cx);
    }

    /// Ticks until the root is no longer `Running` (BehaviorTree.CPP's
    /// `tickWhileRunning`). Each step is a [`Tree::tick_once`], so wake-up
    /// requests are served at once; between steps it sleeps until a leaf's
    /// future wakes it, a node's deadline comes, or the period passes; there
    /// is no busy loop. Needs a tokio runtime; a tree on a
    /// virtual clock is ticked by its test instead.
    pub async fn run(&mut self) -> Status {
        loop {
            let status = self.tick_once();
            if status != Status::Running {
                return status;
            }
            self.wait_for_next_tick().await;
        }
    }

    /// Waits until the next tick is due (see [`Tree::run`]).
    pub async fn wait_for_next_tick(&mut self) {
        if self.wake_now || self.waker_state.woken.load(Ordering::SeqCst) {
            tokio::task::yield_now().await;
            return;
        }
        let now = self.clock.now();
        let mut wait = self.period;
        if let Some(at) = self.wake_at {
            wait = wait.min(at.saturating_sub(now));
        }
        let notified = self.waker_state.notify.notified();
        let timer = self.clock.sleep(wait);
        futures::pin_mut!(notified);
        let _ = futures::future::select(notified, timer).await;
    }

    /// Every node with its parent, depth first (for drawing the tree).
    pub fn outline(&self) -> Vec<OutlineNode> {
        let mut out: Vec<OutlineNode> = Vec::new();
        let mut stack: Vec<usize> = Vec::new();
        self.root.visit(0, &mut |node, depth| {
            stack.truncate(depth);
            let info = node.info();
            out.push(OutlineNode {
                id: info.id,
                parent: stack.last().copied(),
                path: info.path.clone(),
                kind: info.kind.clone(),
                name: info.name.clone(),
                is_leaf: info.is_leaf,
                role: Some(info.role),
            });
            stack.push(info.id);
        });
        out
    }

    /// Visits every node depth first with its depth.
    pub fn visit(&self, f: &mut dyn FnMut(&TreeNode, usize)) {
        self.root.visit(0, f);
    }
}

impl Drop for Tree {
    /// A tree dropped while running halts first, so skills stop the robot.
    fn drop(&mut self) {
        if self.root.status() == Status::Running {
            self.halt();
        }
    }
}

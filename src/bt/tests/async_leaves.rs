use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use crate::bt::{
    BuildOptions, Category, FnSkill, LeafContext, LeafFuture, NodeSpec, PortSpec, PortType,
    Registry, Skill, Status, Value,
};

use super::load;

/// A skill that waits on a tokio timer, counting starts and halts.
struct Waiting {
    starts: Arc<AtomicUsize>,
    halts: Arc<AtomicUsize>,
    dropped: Arc<AtomicUsize>,
}

struct DropFlag(Arc<AtomicUsize>);

impl Drop for DropFlag {
    fn drop(&mut self) {
        self.0.fetch_add(1, Ordering::SeqCst);
    }
}

impl Skill for Waiting {
    fn start(&mut self, ctx: LeafContext) -> LeafFuture {
        self.starts.fetch_add(1, Ordering::SeqCst);
        let flag = DropFlag(self.dropped.clone());
        Box::pin(async move {
            let _flag = flag;
            let ms: u64 = ctx.input("ms")?;
            tokio::time::sleep(Duration::from_millis(ms)).await;
            ctx.set_output("done", true)?;
            Ok(())
        })
    }

    fn on_halt(&mut self) {
        self.halts.fetch_add(1, Ordering::SeqCst);
    }
}

struct Counters {
    starts: Arc<AtomicUsize>,
    halts: Arc<AtomicUsize>,
    dropped: Arc<AtomicUsize>,
}

fn registry() -> (Registry, Counters) {
    let mut r = Registry::with_builtins();
    let c = Counters {
        starts: Arc::default(),
        halts: Arc::default(),
        dropped: Arc::default(),
    };
    let (s, h, d) = (c.starts.clone(), c.halts.clone(), c.dropped.clone());
    let spec = NodeSpec::new("Wait", Category::Leaf, "waits")
        .port(PortSpec::input("ms", PortType::Int))
        .port(PortSpec::output("done", PortType::Bool));
    r.register_skill(spec, move || {
        Box::new(Waiting {
            starts: s.clone(),
            halts: h.clone(),
            dropped: d.clone(),
        })
    });
    r.register_skill(NodeSpec::new("Boom", Category::Leaf, "panics"), || {
        Box::new(FnSkill(|_ctx: LeafContext| -> LeafFuture {
            Box::pin(async { panic!("sensor exploded") })
        }))
    });
    r.register_skill(
        NodeSpec::new("BoomAtStart", Category::Leaf, "panics when started"),
        || {
            Box::new(FnSkill(|_ctx: LeafContext| -> LeafFuture {
                panic!("bad start")
            }))
        },
    );
    (r, c)
}

#[tokio::test]
async fn run_waits_for_the_future_without_busy_looping() {
    let (r, c) = registry();
    let set = load(
        "trees: { M: { root: { Wait: { ms: 120, done: \"{done}\" } } } }",
        &r,
    );
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    tree.set_period(Duration::from_millis(50));
    let started = std::time::Instant::now();
    assert_eq!(tree.run().await, Status::Success);
    let elapsed = started.elapsed();
    assert!(elapsed >= Duration::from_millis(120), "{elapsed:?}");
    // 120 ms at a 50 ms period: a few periodic ticks plus the wake-up, not thousands.
    assert!(tree.ticks() <= 6, "ticked {} times", tree.ticks());
    assert_eq!(tree.blackboard().get("done"), Some(Value::Bool(true)));
    assert_eq!(c.starts.load(Ordering::SeqCst), 1);
}

#[tokio::test]
async fn halting_drops_the_future_then_runs_the_hook() {
    let (r, c) = registry();
    let set = load(
        "trees: { M: { root: { Timeout: { msec: 30, child: { Wait: { ms: 10000 } } } } } }",
        &r,
    );
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    let started = std::time::Instant::now();
    assert_eq!(tree.run().await, Status::Failure);
    assert!(started.elapsed() < Duration::from_secs(2));
    assert_eq!(tree.failure().map(|f| f.code.as_ref()), Some("Timeout"));
    assert_eq!(c.halts.load(Ordering::SeqCst), 1);
    assert_eq!(
        c.dropped.load(Ordering::SeqCst),
        1,
        "the future was dropped"
    );
}

#[tokio::test]
async fn dropping_a_running_tree_halts_it() {
    let (r, c) = registry();
    let set = load("trees: { M: { root: { Wait: { ms: 10000 } } } }", &r);
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    assert_eq!(tree.tick_once(), Status::Running);
    drop(tree);
    assert_eq!(c.halts.load(Ordering::SeqCst), 1);
    assert_eq!(c.dropped.load(Ordering::SeqCst), 1);
}

#[test]
fn a_panicking_skill_fails_with_a_reason() {
    let (r, _) = registry();
    for kind in ["Boom", "BoomAtStart"] {
        let set = load(&format!("trees: {{ M: {{ root: {kind} }} }}"), &r);
        let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
        assert_eq!(tree.tick_once(), Status::Failure);
        let failure = tree.failure().unwrap();
        assert_eq!(failure.code, "Panicked");
        assert!(failure.message.contains(kind), "{failure}");
    }
}

#[test]
fn missing_and_mistyped_inputs_are_failures() {
    let (r, _) = registry();
    let set = load("trees: { M: { root: { Wait: { ms: \"{delay}\" } } } }", &r);
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    assert_eq!(tree.tick_once(), Status::Failure);
    assert_eq!(tree.failure().unwrap().code, "MissingInput");
    // The int port fixes the entry's type: text that is no number is refused.
    let tree = set.instantiate("M", BuildOptions::default()).unwrap();
    assert!(tree.blackboard().set("delay", Value::from("soon")).is_err());
    // A value set before the build keeps its kind, and reading it fails.
    let blackboard = crate::bt::Blackboard::new();
    blackboard.set("delay", Value::from("soon")).unwrap();
    let options = BuildOptions {
        blackboard: Some(blackboard),
        ..BuildOptions::default()
    };
    let mut tree = set.instantiate("M", options).unwrap();
    assert_eq!(tree.tick_once(), Status::Failure);
    assert_eq!(tree.failure().unwrap().code, "PortType");
}

#[test]
fn declared_skills_without_code_fail_with_no_skill() {
    let mut r = Registry::with_builtins();
    r.register_declared(NodeSpec::new("DetectDoor", Category::Leaf, "declared only"));
    let set = load("trees: { M: { root: DetectDoor } }", &r);
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    assert_eq!(tree.tick_once(), Status::Failure);
    assert_eq!(tree.failure().unwrap().code, "NoSkill");
}

/// BehaviorTree.CPP tests/gtest_wakeup.cpp, TEST(WakeUp, BasicTest): the wait
/// after a tick ends when the running leaf finishes, long before the period.
#[tokio::test]
async fn the_wait_between_ticks_ends_when_a_leaf_finishes() {
    let (r, _) = registry();
    let set = load("trees: { M: { root: { Wait: { ms: 10 } } } }", &r);
    let mut tree = set.instantiate("M", BuildOptions::default()).unwrap();
    tree.set_period(Duration::from_millis(200));
    let started = std::time::Instant::now();
    assert_eq!(tree.tick_once(), Status::Running);
    tree.wait_for_next_tick().await;
    let waited = started.elapsed();
    assert!(waited < Duration::from_millis(100), "{waited:?}");
    assert_eq!(tree.tick_once(), Status::Success);
}

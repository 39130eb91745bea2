//! When the tree is re-ticked at once: async controls yield between
//! children, `tick_once` serves the wake-up, `tick_exactly_once` does not.

use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status};

fn test(control: &str, outcome: MockOutcome) -> TreeTest {
    let yaml = format!("trees: {{ M: {{ root: {{ {control}: [A, B, C] }} }} }}");
    TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![outcome.clone()])
        .mock("B", vec![outcome.clone()])
        .mock("C", vec![outcome])
        .load_str(&yaml)
        .unwrap()
}

#[test]
fn tick_exactly_once_stops_where_an_async_control_yields() {
    for (control, outcome, done) in [
        ("AsyncSequence", MockOutcome::success(), Status::Success),
        (
            "SequenceWithMemory",
            MockOutcome::success(),
            Status::Success,
        ),
        ("AsyncFallback", MockOutcome::failure("No"), Status::Failure),
    ] {
        let mut t = test(control, outcome);
        assert_eq!(t.tick_exactly_once(), Status::Running, "{control}");
        assert_eq!((t.calls("A"), t.calls("B")), (1, 0), "{control}");
        assert_eq!(t.tick_exactly_once(), Status::Running, "{control}");
        assert_eq!(t.tick_exactly_once(), done, "{control}");
        assert_eq!(t.calls("C"), 1, "{control}");
        assert_eq!(t.ticks(), 3, "{control}");
    }
}

#[test]
fn tick_once_re_ticks_a_yielding_tree_at_once() {
    for (control, outcome, done) in [
        ("AsyncSequence", MockOutcome::success(), Status::Success),
        (
            "SequenceWithMemory",
            MockOutcome::success(),
            Status::Success,
        ),
        ("AsyncFallback", MockOutcome::failure("No"), Status::Failure),
    ] {
        let mut t = test(control, outcome);
        assert_eq!(t.tick(), done, "{control}");
        assert_eq!(t.ticks(), 3, "{control}");
        assert_eq!(t.step_statuses(), [done], "{control}");
        assert_eq!(t.tree().clock().now().as_millis(), 10, "{control}");
    }
}

#[test]
fn plain_sequence_and_fallback_do_not_yield() {
    for (control, outcome, done) in [
        ("Sequence", MockOutcome::success(), Status::Success),
        ("Fallback", MockOutcome::failure("No"), Status::Failure),
    ] {
        let mut t = test(control, outcome);
        assert_eq!(t.tick_exactly_once(), done, "{control}");
        assert_eq!(t.ticks(), 1, "{control}");
    }
}

#[test]
fn a_child_that_was_running_does_not_make_the_control_yield() {
    let yaml = "trees: { M: { root: { AsyncSequence: [A, B] } } }";
    let mut t = TreeTest::builder(Registry::with_builtins())
        .mock(
            "A",
            vec![MockOutcome::running_then(1, MockOutcome::success())],
        )
        .mock("B", vec![MockOutcome::success()])
        .load_str(yaml)
        .unwrap();
    assert_eq!(t.tick_exactly_once(), Status::Running);
    assert_eq!(t.tick_exactly_once(), Status::Success);
    assert_eq!(t.calls("B"), 1);
}

#[test]
fn halting_between_children_resets_an_async_sequence_but_not_the_memory() {
    let mut t = test("AsyncSequence", MockOutcome::success());
    assert_eq!(t.tick_exactly_once(), Status::Running);
    t.halt();
    assert_eq!(t.tick_exactly_once(), Status::Running);
    assert_eq!((t.calls("A"), t.calls("B")), (2, 0));

    let mut t = test("SequenceWithMemory", MockOutcome::success());
    assert_eq!(t.tick_exactly_once(), Status::Running);
    t.halt();
    assert_eq!(t.tick_exactly_once(), Status::Running);
    assert_eq!((t.calls("A"), t.calls("B")), (1, 1));
}

#[test]
fn a_tree_that_yields_forever_still_returns_from_tick_once() {
    let yaml = "trees: { M: { root: { Repeat: { num_cycles: -1, child: A } } } }";
    let mut t = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![MockOutcome::success()])
        .load_str(yaml)
        .unwrap();
    assert_eq!(t.tick(), Status::Running);
    assert_eq!(t.ticks(), 1 + u64::from(crate::bt::tree::MAX_WAKE_RETICKS));
}

#[test]
fn a_status_script_mock_returns_what_the_script_says_and_runs_its_post_script() {
    let yaml = "trees: { M: { root: { RetryUntilSuccessful: { num_attempts: 5, child: A } } } }";
    let mock =
        MockOutcome::status_script("counter > 2 ? 'SUCCESS' : FAILURE", Some("counter += 1"))
            .unwrap();
    let mut t = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![mock])
        .entry("counter", 0)
        .load_str(yaml)
        .unwrap();
    assert_eq!(t.run(20), Status::Success);
    assert_eq!(t.calls("A"), 4);
    assert_eq!(
        t.blackboard().get("counter"),
        Some(crate::bt::Value::from(4))
    );
}

#[test]
fn a_status_script_that_names_no_status_fails_with_script_error() {
    for code in ["IDLE", "'maybe'", "7", "missing"] {
        let yaml = "trees: { M: { root: A } }";
        let mut t = TreeTest::builder(Registry::with_builtins())
            .mock("A", vec![MockOutcome::status_script(code, None).unwrap()])
            .load_str(yaml)
            .unwrap();
        assert_eq!(t.run(5), Status::Failure, "{code}");
        let code_seen = t.tree().failure().map(|f| f.code.clone());
        assert_eq!(code_seen.as_deref(), Some("ScriptError"), "{code}");
    }
    assert!(MockOutcome::status_script("1 +", None).is_err());
}

#[test]
fn a_running_status_script_is_evaluated_again_next_tick() {
    let yaml = "trees: { M: { root: A } }";
    let mock = MockOutcome::status_script("n < 2 ? RUNNING : SUCCESS", Some("n += 1")).unwrap();
    let mut t = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![mock])
        .entry("n", 0)
        .load_str(yaml)
        .unwrap();
    assert_eq!(t.run(10), Status::Success);
    assert_eq!(
        t.step_statuses(),
        [Status::Running, Status::Running, Status::Success]
    );
    assert_eq!(t.calls("A"), 1);
}

/// BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, TwoAsyncNodesInReactiveSequence).
#[test]
fn a_reactive_sequence_refuses_two_async_sequences() {
    let r = Registry::with_builtins();
    let two = "trees: { M: { root: { ReactiveSequence: [ { AsyncSequence: [AlwaysSuccess] }, { AsyncSequence: [AlwaysSuccess] } ] } } }";
    assert!(
        super::build_error(two, &r).contains("more than one AsyncSequence child"),
        "{}",
        super::build_error(two, &r)
    );
    let one = "trees: { M: { root: { ReactiveSequence: [ { AsyncSequence: [AlwaysSuccess] }, { Sequence: [AlwaysSuccess] } ] } } }";
    assert_eq!(super::build_error(one, &r), "<built without errors>");
}

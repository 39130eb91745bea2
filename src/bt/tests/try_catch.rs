use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status};

use super::errors;

#[test]
fn the_node_fails_with_the_try_reason_whatever_the_catch_does() {
    for catch in [
        MockOutcome::success(),
        MockOutcome::failure("CleanupFailed"),
    ] {
        let mut test = TreeTest::builder(Registry::with_builtins())
            .mock("Try", vec![MockOutcome::failure("GraspMissed")])
            .mock("Catch", vec![MockOutcome::running_then(1, catch)])
            .load_str("trees: { M: { root: { TryCatch: [Try, Catch] } } }")
            .unwrap();
        assert_eq!(test.run(10), Status::Failure);
        assert_eq!(test.ticks(), 2);
        assert_eq!(
            test.tree().failure().map(|f| f.code.as_ref()),
            Some("GraspMissed")
        );
    }
}

#[test]
fn all_try_children_skipped_is_skipped() {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![MockOutcome::Skipped])
        .mock("Catch", vec![MockOutcome::success()])
        .load_str("trees: { M: { root: { TryCatch: [A, A, Catch] } } }")
        .unwrap();
    assert_eq!(test.run(10), Status::Skipped);
    assert_eq!(test.calls("Catch"), 0);
}

#[test]
fn catch_on_halt_cleans_up_without_changing_the_halting_reason() {
    let yaml = "trees: { M: { root: { ReactiveSequence: [Guard, { TryCatch: { catch_on_halt: true, children: [Work, Catch] } }] } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock(
            "Guard",
            vec![MockOutcome::success(), MockOutcome::failure("DoorMoved")],
        )
        .mock("Work", vec![MockOutcome::running_until_halted()])
        .mock("Catch", vec![MockOutcome::failure("CleanupFailed")])
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.run(10), Status::Failure);
    assert_eq!((test.halted("Work"), test.calls("Catch")), (1, 1));
    assert_eq!(
        test.tree().failure().map(|f| f.code.as_ref()),
        Some("DoorMoved")
    );
}

#[test]
fn a_running_cleanup_on_halt_is_halted_and_a_halt_in_the_catch_does_not_restart_it() {
    let yaml =
        "trees: { M: { root: { TryCatch: { catch_on_halt: \"{c}\", children: [Work, Catch] } } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Work", vec![MockOutcome::running_until_halted()])
        .mock("Catch", vec![MockOutcome::running_until_halted()])
        .entry("c", true)
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.halt();
    assert_eq!((test.calls("Catch"), test.halted("Catch")), (1, 1));

    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Work", vec![MockOutcome::failure("GraspMissed")])
        .mock("Catch", vec![MockOutcome::running_until_halted()])
        .entry("c", true)
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.halt();
    assert_eq!((test.calls("Catch"), test.halted("Catch")), (1, 1));
}

#[test]
fn two_children_at_least() {
    let e = errors(
        "trees: { M: { root: { TryCatch: [AlwaysSuccess] } } }",
        &Registry::with_builtins(),
    );
    assert!(
        e.contains("TryCatch needs at least 2 children, has 1"),
        "{e}"
    );
}

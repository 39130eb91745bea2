use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status, Value};

use super::{build_error, errors};

fn run(yaml: &str, a: i64) -> (Status, Option<String>, usize) {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Act", vec![MockOutcome::success()])
        .entry("a", a)
        .load_str(yaml)
        .unwrap();
    let status = test.run(10);
    let reason = test.tree().failure().map(|f| f.code.to_string());
    (status, reason, test.calls("Act"))
}

#[test]
fn the_child_runs_only_when_the_condition_holds() {
    let yaml = "trees: { M: { root: { Precondition: { if: \"a > 1\", child: Act } } } }";
    assert_eq!(run(yaml, 2), (Status::Success, None, 1));
    assert_eq!(
        run(yaml, 0),
        (Status::Failure, Some("ConditionFalse".into()), 0)
    );
    let skip =
        "trees: { M: { root: { Precondition: { if: \"a > 1\", else: SKIPPED, child: Act } } } }";
    assert_eq!(run(skip, 0), (Status::Skipped, None, 0));
    let from_entry =
        "trees: { M: { root: { Precondition: { if: \"a > 1\", else: \"{e}\", child: Act } } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Act", vec![MockOutcome::success()])
        .entry("a", 0)
        .entry("e", "SUCCESS")
        .load_str(from_entry)
        .unwrap();
    assert_eq!(test.run(10), Status::Success);
}

#[test]
fn a_script_error_fails_with_script_error() {
    let yaml = "trees: { M: { root: { Precondition: { if: \"missing > 1\", child: Act } } } }";
    assert_eq!(
        run(yaml, 0),
        (Status::Failure, Some("ScriptError".into()), 0)
    );
}

#[test]
fn after_a_halt_the_condition_is_checked_again() {
    let yaml = "trees: { M: { root: { Precondition: { if: \"a == 1\", child: Act } } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Act", vec![MockOutcome::running_until_halted()])
        .entry("a", 1)
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.blackboard().set("a", Value::from(2)).unwrap();
    assert_eq!(test.tick(), Status::Running, "not checked while running");
    test.halt();
    assert_eq!(test.tick(), Status::Failure);
    assert_eq!(test.calls("Act"), 1);
}

#[test]
fn bad_parameters_are_refused_before_running() {
    let r = Registry::with_builtins();
    let e = errors(
        "trees: { M: { root: { Precondition: { if: \"a >\", child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("Precondition"), "{e}");
    let e = build_error(
        "trees: { M: { root: { Precondition: { if: \"true\", else: IDLE, child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("'IDLE' is not SUCCESS"), "{e}");
    let e = errors(
        "trees: { M: { root: { Precondition: { child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("required port 'if'"), "{e}");
}

use crate::bt::script::Script;
use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status, Value};

use super::{build_error, errors};

/// Runs `kind` over `queue` with a child that folds each value into `sum`
/// (`sum * 10 + v`, so the order shows); gives the status, `sum` and ticks.
fn run(kind: &str, queue: &str, entries: &[(&str, Value)]) -> (Status, Option<Value>, u64) {
    let yaml = format!(
        "trees: {{ M: {{ root: {{ {kind}: {{ queue: {queue}, value: \"{{v}}\", child: Record }} }} }} }}"
    );
    let record = Script::parse("sum := sum * 10 + v").unwrap();
    let mut builder = TreeTest::builder(Registry::with_builtins())
        .mock("Record", vec![MockOutcome::Script(record)])
        // `sum` keeps the kind of its first value: a real for real elements.
        .entry(
            "sum",
            if kind == "LoopDouble" {
                Value::from(0.0)
            } else {
                Value::from(0)
            },
        );
    for (k, v) in entries {
        builder = builder.entry(k, v.clone());
    }
    let mut test = builder.load_str(&yaml).unwrap();
    let status = test.run(20);
    (status, test.blackboard().get("sum"), test.ticks())
}

#[test]
fn one_element_per_tick_then_if_empty() {
    assert_eq!(
        run("LoopInt", "\"1;2;3\"", &[]),
        (Status::Success, Some(Value::from(123)), 4)
    );
    assert_eq!(
        run("LoopInt", "[4, 5]", &[]),
        (Status::Success, Some(Value::from(45)), 3)
    );
    assert_eq!(
        run("LoopDouble", "\"0.5;1.5\"", &[]),
        (Status::Success, Some(Value::from(6.5)), 3)
    );
}

#[test]
fn a_queue_from_an_entry_is_read_when_the_loop_starts_and_left_as_it_is() {
    let list = serde_json::json!([7, 8]);
    assert_eq!(
        run("LoopInt", "\"{q}\"", &[("q", list.clone())]),
        (Status::Success, Some(Value::from(78)), 3)
    );
    assert_eq!(
        run("LoopInt", "\"{q}\"", &[("q", Value::from("9;1"))]),
        (Status::Success, Some(Value::from(91)), 3)
    );
    assert_eq!(
        run("LoopInt", "\"{q}\"", &[]),
        (Status::Success, Some(Value::from(0)), 1),
        "an unset entry is an empty queue"
    );
    let (status, _, _) = run("LoopInt", "\"{q}\"", &[("q", Value::from("1;x"))]);
    assert_eq!(status, Status::Failure);
}

#[test]
fn an_empty_queue_returns_if_empty() {
    let yaml = |if_empty: &str| {
        format!("trees: {{ M: {{ root: {{ LoopString: {{ queue: \"\", if_empty: {if_empty}, child: Record }} }} }} }}")
    };
    for (word, want) in [
        ("SUCCESS", Status::Success),
        ("FAILURE", Status::Failure),
        ("SKIPPED", Status::Skipped),
    ] {
        let mut test = TreeTest::builder(Registry::with_builtins())
            .mock("Record", vec![MockOutcome::success()])
            .load_str(&yaml(word))
            .unwrap();
        assert_eq!(test.run(5), want);
        assert_eq!(test.calls("Record"), 0);
        if want == Status::Failure {
            assert_eq!(
                test.tree().failure().map(|f| f.code.as_ref()),
                Some("QueueEmpty")
            );
        }
    }
}

#[test]
fn a_running_child_keeps_its_element_and_a_failure_ends_the_loop() {
    let yaml = "trees: { M: { root: { LoopBool: { queue: \"true;false;true\", value: \"{v}\", child: Act } } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock(
            "Act",
            vec![
                MockOutcome::running_then(2, MockOutcome::success()),
                MockOutcome::failure("GraspMissed"),
            ],
        )
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.run(20), Status::Failure);
    assert_eq!(test.ticks(), 4);
    assert_eq!(test.calls("Act"), 2);
    assert_eq!(test.blackboard().get("v"), Some(Value::Bool(false)));
    assert_eq!(
        test.tree().failure().map(|f| f.code.as_ref()),
        Some("GraspMissed")
    );
}

#[test]
fn a_halted_loop_starts_over() {
    let yaml = "trees: { M: { root: { LoopInt: { queue: [1, 2], value: \"{v}\", child: Act } } } }";
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Act", vec![MockOutcome::success()])
        .load_str(yaml)
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.halt();
    assert_eq!(test.tick(), Status::Running);
    assert_eq!(test.blackboard().get("v"), Some(Value::from(1)));
}

#[test]
fn bad_literal_queues_are_refused_before_running() {
    let r = Registry::with_builtins();
    let e = build_error(
        "trees: { M: { root: { LoopInt: { queue: \"1;two\", child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("'two' is not an integer"), "{e}");
    let e = build_error(
        "trees: { M: { root: { LoopDouble: { queue: [1, x], child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("is not a number"), "{e}");
    let e = errors(
        "trees: { M: { root: { LoopInt: { queue: [1], value: 3, child: AlwaysSuccess } } } }",
        &r,
    );
    assert!(e.contains("must name a blackboard entry"), "{e}");
}

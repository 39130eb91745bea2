use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status, Value};

use super::errors;

fn switch3(variable: &str) -> String {
    format!(
        "trees: {{ M: {{ root: {{ Switch3: {{ variable: \"{variable}\", case_1: \"1\", case_2: \"42\", \
         case_3: RED, children: [A, B, C, D] }} }} }} }}"
    )
}

fn chosen(var: Option<Value>) -> Vec<usize> {
    let mut builder = TreeTest::builder(Registry::with_builtins());
    for kind in ["A", "B", "C", "D"] {
        builder = builder.mock(kind, vec![MockOutcome::success()]);
    }
    if let Some(v) = var {
        builder = builder.entry("x", v);
    }
    let mut test = builder.load_str(&switch3("{x}")).unwrap();
    assert_eq!(test.run(5), Status::Success);
    ["A", "B", "C", "D"].map(|k| test.calls(k)).to_vec()
}

#[test]
fn the_first_equal_case_or_the_default_is_ticked() {
    assert_eq!(chosen(None), [0, 0, 0, 1], "unset: default");
    assert_eq!(chosen(Some(Value::from("1"))), [1, 0, 0, 0]);
    assert_eq!(chosen(Some(Value::from(42))), [0, 1, 0, 0], "a number");
    assert_eq!(chosen(Some(Value::from(42.0))), [0, 1, 0, 0]);
    assert_eq!(chosen(Some(Value::from("42.0"))), [0, 1, 0, 0]);
    assert_eq!(chosen(Some(Value::from("42x"))), [0, 0, 0, 1]);
    assert_eq!(chosen(Some(Value::from(true))), [1, 0, 0, 0], "true is 1");
    assert_eq!(
        chosen(Some(Value::from("RED"))),
        [0, 0, 1, 0],
        "an enum name"
    );
    assert_eq!(chosen(Some(serde_json::json!([1]))), [0, 0, 0, 1]);
}

#[test]
fn a_case_may_be_an_entry_and_an_unset_case_matches_nothing() {
    let yaml = "trees: { M: { root: { Switch2: { variable: \"{x}\", case_1: \"{c}\", children: [A, B, C] } } } }";
    let run = |c: Option<&str>| {
        let mut builder = TreeTest::builder(Registry::with_builtins())
            .mock("A", vec![MockOutcome::success()])
            .mock("B", vec![MockOutcome::success()])
            .mock("C", vec![MockOutcome::success()])
            .entry("x", "go");
        if let Some(c) = c {
            builder = builder.entry("c", c);
        }
        let mut test = builder.load_str(yaml).unwrap();
        test.run(5);
        (test.calls("A"), test.calls("B"), test.calls("C"))
    };
    assert_eq!(run(Some("go")), (1, 0, 0));
    assert_eq!(run(Some("stop")), (0, 0, 1));
    assert_eq!(run(None), (0, 0, 1), "case_2 is not given, case_1 is unset");
}

#[test]
fn a_changed_match_halts_the_running_child_and_failures_keep_their_reason() {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![MockOutcome::running_until_halted()])
        .mock("B", vec![MockOutcome::success()])
        .mock("C", vec![MockOutcome::success()])
        .mock("D", vec![MockOutcome::failure("NoDoorFound")])
        .entry("x", "1")
        .load_str(&switch3("{x}"))
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.blackboard().set("x", Value::from("none")).unwrap();
    assert_eq!(test.tick(), Status::Failure);
    assert_eq!(test.halted("A"), 1);
    assert_eq!(
        test.tree().failure().map(|f| f.code.as_ref()),
        Some("NoDoorFound")
    );
}

#[test]
fn the_child_count_is_checked_at_load() {
    let e = errors(
        "trees: { M: { root: { Switch2: { variable: \"{x}\", case_1: a, children: [AlwaysSuccess, AlwaysSuccess] } } } }",
        &Registry::with_builtins(),
    );
    assert!(e.contains("Switch2 needs 3 children, has 2"), "{e}");
    let e = errors(
        "trees: { M: { root: { Switch2: { case_1: a, children: [AlwaysSuccess, AlwaysSuccess, AlwaysSuccess] } } } }",
        &Registry::with_builtins(),
    );
    assert!(e.contains("required port 'variable'"), "{e}");
}

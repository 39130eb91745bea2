use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status};

fn run(yaml: &str, mocks: &[(&str, Vec<MockOutcome>)]) -> (Status, Option<String>) {
    let mut builder = TreeTest::builder(Registry::with_builtins());
    for (k, v) in mocks {
        builder = builder.mock(k, v.clone());
    }
    let mut test = builder.load_str(yaml).unwrap();
    let status = test.run(100);
    (status, test.tree().failure().map(|f| f.code.to_string()))
}

#[test]
fn the_deepest_failure_reason_reaches_the_root() {
    let (s, r) = run(
        "trees: { M: { root: { Sequence: [ { Fallback: [A, B] } ] } } }",
        &[
            ("A", vec![MockOutcome::failure("NoDoorFound")]),
            ("B", vec![MockOutcome::failure("NoHandleFound")]),
        ],
    );
    assert_eq!((s, r.as_deref()), (Status::Failure, Some("NoHandleFound")));
}

#[test]
fn an_exhausted_retry_keeps_the_last_reason() {
    let (s, r) = run(
        "trees: { M: { root: { RetryUntilSuccessful: { num_attempts: 2, child: A } } } }",
        &[(
            "A",
            vec![
                MockOutcome::failure("GraspMissed"),
                MockOutcome::failure("GripperSlipped"),
            ],
        )],
    );
    assert_eq!((s, r.as_deref()), (Status::Failure, Some("GripperSlipped")));
}

#[test]
fn a_recovered_failure_does_not_leak_into_a_later_one() {
    let (s, r) = run(
        "trees: { M: { root: { Sequence: [ { ForceSuccess: A }, { Inverter: B } ] } } }",
        &[
            ("A", vec![MockOutcome::failure("GraspMissed")]),
            ("B", vec![MockOutcome::success()]),
        ],
    );
    assert_eq!((s, r.as_deref()), (Status::Failure, Some("Inverted")));
}

#[test]
fn leaf_failures_are_traced_with_their_reason() {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("Unlatch", vec![MockOutcome::failure("Latched")])
        .load_str("trees: { M: { root: { Sequence: [Unlatch] } } }")
        .unwrap();
    test.run(10);
    let stats = test.stats();
    let event = stats
        .events
        .iter()
        .find(|e| e.node.kind == "Unlatch" && e.to == Status::Failure)
        .unwrap();
    assert_eq!(event.reason.as_ref().unwrap().code, "Latched");
    let json = serde_json::to_value(event.record()).unwrap();
    assert_eq!(json["reason"], "Latched");
    assert_eq!(json["path"], "M/Sequence/Unlatch");
    assert_eq!(json["tick"], 1);
}

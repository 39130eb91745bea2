use crate::bt::testing::{MockOutcome, TreeTest};
use crate::bt::{Registry, Status};

const TREE: &str = "
trees:
  M:
    root:
      Sequence:
        - Parallel:
            success_count: 2
            children:
              - A
              - Sequence: [B]
";

#[test]
fn halting_goes_deepest_first() {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![MockOutcome::running_until_halted()])
        .mock("B", vec![MockOutcome::running_until_halted()])
        .load_str(TREE)
        .unwrap();
    assert_eq!(test.tick(), Status::Running);
    test.halt();
    let stats = test.stats();
    let halts: Vec<&str> = stats
        .events
        .iter()
        .filter(|e| e.halted)
        .map(|e| e.node.path.as_str())
        .collect();
    assert_eq!(halts.len(), 5, "{halts:?}");
    for (i, outer) in halts.iter().enumerate() {
        for inner in &halts[i + 1..] {
            assert!(
                !inner.starts_with(&format!("{outer}/")),
                "{inner} halted after its ancestor {outer}"
            );
        }
    }
    assert_eq!(stats.halted("A"), 1);
    assert_eq!(stats.halted("B"), 1);
}

#[test]
fn a_finished_control_node_leaves_no_child_running() {
    let mut test = TreeTest::builder(Registry::with_builtins())
        .mock("A", vec![MockOutcome::running_until_halted()])
        .mock("B", vec![MockOutcome::failure("Latched")])
        .load_str("trees: { M: { root: { Parallel: [A, B] } } }")
        .unwrap();
    assert_eq!(test.tick(), Status::Failure);
    let mut running = Vec::new();
    test.tree().visit(&mut |n, _| {
        if n.status() == Status::Running {
            running.push(n.info().path.clone());
        }
    });
    assert!(running.is_empty(), "{running:?}");
    assert_eq!(test.halted("A"), 1);
}

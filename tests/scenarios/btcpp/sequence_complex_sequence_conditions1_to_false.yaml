# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(ComplexSequenceTest, ComplexSequenceConditions1ToFalse).
run_ticks: 2
description: "Condition 1 turning false while the action runs fails the reactive sequence and halts the action."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Sequence: [Condition1, Condition2]
          - Action1
mocks:
  Condition1: [success, failure]
  Condition2: [success]
  Action1: [{running: 10, then: success}]
expect:
  status: failure
  step_statuses: [running, failure]
  calls: { Action1: 1 }
  halted: { Action1: 1 }

# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(ComplexSequenceTest, ComplexSequenceConditionsTrue).
run_ticks: 1
description: "A reactive sequence whose condition sequence succeeds runs its action; the conditions are reset."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Sequence: [Condition1, Condition2]
          - Action1
mocks:
  Condition1: [success]
  Condition2: [success]
  Action1: [{running: 10, then: success}]
expect:
  status: running
  calls: { Condition1: 1, Condition2: 1, Action1: 1 }
  halted: { Action1: 0 }

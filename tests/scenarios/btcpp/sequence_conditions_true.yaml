# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(ComplexSequence2ActionsTest, ConditionsTrue).
# The test sleeps until the first action is done; here it finishes on the third tick.
run_ticks: 3
description: "Two sequences of a condition and an async action: the second starts only once the first action is done."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Sequence: [Condition1, Action1]
          - Sequence: [Condition2, Action2]
mocks:
  Condition1: [success]
  Condition2: [success]
  Action1: [{running: 2, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running, running]
  calls: { Condition1: 1, Action1: 1, Condition2: 1, Action2: 1 }
  ticked: { Condition1: 1, Condition2: 1 }

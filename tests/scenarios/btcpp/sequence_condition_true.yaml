# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(SimpleSequenceTest, ConditionTrue).
run_ticks: 1
description: "A true condition lets the sequence start its async action: the sequence is running."
inline:
  trees:
    Main:
      root:
        Sequence: [Condition, Action]
mocks:
  Condition: [success]
  Action: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running]
  calls: { Condition: 1, Action: 1 }

# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(ComplexSequenceWithMemoryTest, ConditionsTrue).
run_ticks: 1
description: "Nested sequences with memory: the conditions succeed, the first action runs, the second waits."
inline:
  trees:
    Main:
      root:
        SequenceWithMemory:
          - SequenceWithMemory: [Condition1, Condition2]
          - SequenceWithMemory: [Action1, Action2]
mocks:
  Condition1: [success]
  Condition2: [success]
  Action1: [{running: 10, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running]
  calls: { Condition1: 1, Condition2: 1, Action1: 1, Action2: 0 }

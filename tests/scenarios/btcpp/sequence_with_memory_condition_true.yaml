# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(SimpleSequenceWithMemoryTest, ConditionTrue).
run_ticks: 1
description: "The condition succeeds, the sequence yields, and is re-ticked at once into the running action."
inline:
  trees:
    Main:
      root:
        SequenceWithMemory: [Condition, Action]
mocks:
  Condition: [success]
  Action: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running]
  statuses: [running, running]
  calls: { Condition: 1, Action: 1 }

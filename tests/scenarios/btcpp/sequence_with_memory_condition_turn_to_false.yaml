# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(SimpleSequenceWithMemoryTest, ConditionTurnToFalse).
run_ticks: 2
description: "Once past the condition, the sequence with memory does not check it again: the action keeps running."
inline:
  trees:
    Main:
      root:
        SequenceWithMemory: [Condition, Action]
mocks:
  Condition: [success, failure]
  Action: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running]
  ticked: { Condition: 1 }
  calls: { Action: 1 }

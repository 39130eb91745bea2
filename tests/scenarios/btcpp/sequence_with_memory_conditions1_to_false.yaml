# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(ComplexSequenceWithMemoryTest, Conditions1ToFalse).
run_ticks: 2
description: "A condition turning false after its sequence succeeded changes nothing: the first action keeps running."
inline:
  trees:
    Main:
      root:
        SequenceWithMemory:
          - SequenceWithMemory: [Condition1, Condition2]
          - SequenceWithMemory: [Action1, Action2]
mocks:
  Condition1: [success, failure]
  Condition2: [success]
  Action1: [{running: 10, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running]
  ticked: { Condition1: 1, Condition2: 1 }
  calls: { Action1: 1, Action2: 0 }
  halted: { Action1: 0 }

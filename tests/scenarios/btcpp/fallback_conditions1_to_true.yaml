# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(ComplexFallbackWithMemoryTest, Conditions1ToTrue).
run_ticks: 2
description: "Condition 1 turning true while the first action runs is not seen: the action keeps running."
inline:
  trees:
    Main:
      root:
        Fallback:
          - Fallback: [Condition1, Condition2]
          - Fallback: [Action1, Action2]
mocks:
  Condition1: [failure, success]
  Condition2: [failure]
  Action1: [{running: 10, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running]
  ticked: { Condition1: 1, Condition2: 1 }
  calls: { Action1: 1, Action2: 0 }
  halted: { Action1: 0 }

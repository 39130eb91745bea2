# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(ComplexFallbackWithMemoryTest, ConditionsFalse).
run_ticks: 1
description: "Both conditions fail: the first action runs, the second waits."
inline:
  trees:
    Main:
      root:
        Fallback:
          - Fallback: [Condition1, Condition2]
          - Fallback: [Action1, Action2]
mocks:
  Condition1: [failure]
  Condition2: [failure]
  Action1: [{running: 10, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running]
  calls: { Action1: 1, Action2: 0 }

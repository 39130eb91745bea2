# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(ReactiveFallbackTest, Condition1ToTrue).
run_ticks: 2
description: "Condition 1 turning true while the action runs makes the reactive fallback succeed and halt the action."
inline:
  trees:
    Main:
      root:
        ReactiveFallback: [Condition1, Condition2, Action1]
mocks:
  Condition1: [failure, success]
  Condition2: [failure]
  Action1: [{running: 10, then: success}]
expect:
  status: success
  step_statuses: [running, success]
  calls: { Action1: 1 }
  halted: { Action1: 1 }

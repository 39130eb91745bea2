# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(ComplexFallbackWithMemoryTest, Action1Failed).
# The test sleeps until the first action is done; here it fails on the third tick.
run_ticks: 3
description: "The first action fails after running: the second action starts in the same tick."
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
  Action1: [{running: 2, then: failure}]
  Action2: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running, running]
  calls: { Condition1: 1, Condition2: 1, Action1: 1, Action2: 1 }
  halted: { Action1: 0 }

# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(SimpleFallbackWithMemoryTest, ConditionFalse).
run_ticks: 1
description: "A false condition makes the fallback start its action."
inline:
  trees:
    Main:
      root:
        Fallback: [Condition, Action]
mocks:
  Condition: [failure]
  Action: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running]
  calls: { Condition: 1, Action: 1 }

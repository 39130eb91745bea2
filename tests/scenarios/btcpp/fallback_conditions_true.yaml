# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(ComplexFallbackWithMemoryTest, ConditionsTrue).
run_ticks: 1
description: "The first condition succeeds: the whole fallback succeeds with no action started."
inline:
  trees:
    Main:
      root:
        Fallback:
          - Fallback: [Condition1, Condition2]
          - Fallback: [Action1, Action2]
mocks:
  Condition1: [success]
  Condition2: [success]
  Action1: [{running: 10, then: success}]
  Action2: [{running: 10, then: success}]
expect:
  status: success
  step_statuses: [success]
  calls: { Condition2: 0, Action1: 0, Action2: 0 }

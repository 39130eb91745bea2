# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(SimpleFallbackTest, ConditionTrue).
run_ticks: 1
description: "A true condition makes the fallback succeed without its action."
inline:
  trees:
    Main:
      root:
        Fallback: [Condition, Action]
mocks:
  Condition: [success]
  Action: [{running: 10, then: success}]
expect:
  status: success
  step_statuses: [success]
  calls: { Action: 0 }

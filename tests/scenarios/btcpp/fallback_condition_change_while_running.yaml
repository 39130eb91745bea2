# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(SimpleFallbackTest, ConditionChangeWhileRunning).
run_ticks: 2
description: "A plain fallback does not re-check its failed condition while the action runs."
inline:
  trees:
    Main:
      root:
        Fallback: [Condition, Action]
mocks:
  Condition: [failure, success]
  Action: [{running: 10, then: success}]
expect:
  status: running
  step_statuses: [running, running]
  ticked: { Condition: 1 }
  calls: { Action: 1 }

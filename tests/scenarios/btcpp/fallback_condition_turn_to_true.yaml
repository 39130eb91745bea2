# Ported from BehaviorTree.CPP tests/gtest_fallback.cpp, TEST_F(SimpleFallbackWithMemoryTest, ConditionTurnToTrue).
run_ticks: 2
description: "The condition turning true is not seen while the action runs."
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
  halted: { Action: 0 }

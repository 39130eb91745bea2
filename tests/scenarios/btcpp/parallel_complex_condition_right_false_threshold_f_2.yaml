# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(ComplexParallelTest, ConditionRightFalse_thresholdF_2).
# The second tick comes after 500 ms, when every action (100, 200, 400 ms) is done.
description: "With failure_count 2 the right Parallel survives its failed condition and runs its action; the left one succeeds on ActL1 (halting ActL2) and the right one on ActR, both on the second tick."
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          children:
            - Parallel: { success_count: 3, children: [CondL1, ActL1, CondL2, ActL2] }
            - Parallel: { success_count: 1, failure_count: 2, children: [CondR, ActR] }
mocks:
  CondL1: [success]
  ActL1: [{running: 1, then: success}]
  CondL2: [success]
  ActL2: [{running: 1, then: success}]
  CondR: [failure]
  ActR: [{running: 1, then: success}]
expect:
  status: success
  statuses: [running, success]
  ticked: { CondR: 1, ActR: 2 }
  halted: { ActL2: 1, ActR: 0 }

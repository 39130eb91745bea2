# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(ComplexParallelTest, ConditionRightFalseAction1Done).
# Ticks at 0, 300 and 600 ms; the left actions take 100 and 200 ms, ActR 400 ms.
description: "The left Parallel (4 of 4) succeeds on the second tick and is not ticked again; the root waits for the right one's action on the third."
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          children:
            - Parallel: { success_count: 4, children: [CondL1, ActL1, CondL2, ActL2] }
            - Parallel: { success_count: 1, failure_count: 2, children: [CondR, ActR] }
mocks:
  CondL1: [success]
  ActL1: [{running: 1, then: success}]
  CondL2: [success]
  ActL2: [{running: 1, then: success}]
  CondR: [failure]
  ActR: [{running: 2, then: success}]
expect:
  status: success
  statuses: [running, running, success]
  ticked: { CondL1: 1, ActL1: 2, ActL2: 2, CondR: 1, ActR: 3 }
  halted: { ActR: 0 }

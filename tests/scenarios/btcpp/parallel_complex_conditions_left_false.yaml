# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(ComplexParallelTest, ConditionsLeftFalse).
description: "Left needs 3 of 4 and two conditions fail: it can no longer succeed and fails (failure_count 3 not reached), so the root fails before the right side runs."
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          children:
            - Parallel: { success_count: 3, failure_count: 3, children: [CondL1, ActL1, CondL2, ActL2] }
            - Parallel: { success_count: 1, children: [CondR, ActR] }
mocks:
  CondL1: [failure]
  ActL1: [running]
  CondL2: [failure]
  ActL2: [running]
  CondR: [success]
  ActR: [running]
expect:
  status: failure
  statuses: [failure]
  calls: { ActL1: 1, ActL2: 0, CondR: 0, ActR: 0 }
  halted: { ActL1: 1 }

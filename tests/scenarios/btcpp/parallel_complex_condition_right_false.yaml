# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(ComplexParallelTest, ConditionRightFalse).
description: "The right Parallel fails on its condition (failure_count 1), so the root fails on the first tick and halts the left actions."
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          children:
            - Parallel: { success_count: 3, children: [CondL1, ActL1, CondL2, ActL2] }
            - Parallel: { success_count: 1, children: [CondR, ActR] }
mocks:
  CondL1: [success]
  ActL1: [running]
  CondL2: [success]
  ActL2: [running]
  CondR: [failure]
  ActR: [running]
expect:
  status: failure
  statuses: [failure]
  calls: { ActR: 0 }
  halted: { ActL1: 1, ActL2: 1 }

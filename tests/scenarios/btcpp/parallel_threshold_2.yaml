# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(SimpleParallelTest, Threshold_2).
description: "success_count 2: the second condition's success ends the Parallel on the first tick, halting Action1 before Action2 starts."
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: 2, children: [Condition1, Action1, Condition2, Action2] }
mocks:
  Condition1: [success]
  Action1: [running]
  Condition2: [success]
  Action2: [running]
expect:
  status: success
  statuses: [success]
  calls: { Action1: 1, Action2: 0 }
  halted: { Action1: 1 }

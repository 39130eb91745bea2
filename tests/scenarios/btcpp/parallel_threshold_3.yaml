# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(SimpleParallelTest, Threshold_3).
# Action1 takes 100 ms, Action2 500 ms, the second tick comes after 150 ms: here 1 tick and forever.
description: "success_count 3 of 4: the second tick's third success ends the Parallel and halts the action still running."
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: 3, children: [Condition1, Action1, Condition2, Action2] }
mocks:
  Condition1: [success]
  Action1: [{running: 1, then: success}]
  Condition2: [success]
  Action2: [running]
expect:
  status: success
  statuses: [running, success]
  ticked: { Condition1: 1, Condition2: 1, Action1: 2 }
  halted: { Action1: 0, Action2: 1 }

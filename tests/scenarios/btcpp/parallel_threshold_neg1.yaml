# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(SimpleParallelTest, Threshold_neg1).
# Action1 takes 100 ms, Action2 500 ms, ticks at 0, 150 and 800 ms: here 1 and 2 ticks of running.
description: "success_count -1 means all four: one success short the Parallel keeps running, and succeeds once the slow action ends."
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: -1, children: [Condition1, Action1, Condition2, Action2] }
mocks:
  Condition1: [success]
  Action1: [{running: 1, then: success}]
  Condition2: [success]
  Action2: [{running: 2, then: success}]
expect:
  status: success
  statuses: [running, running, success]
  ticked: { Condition1: 1, Condition2: 1, Action1: 2, Action2: 3 }
  halted: { Action2: 0 }

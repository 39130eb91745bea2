# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(SimpleParallelTest, Threshold_thresholdFneg1).
# The actions fail after 100 ms and 200 ms and the second tick comes after 250 ms: here after 1 tick.
description: "failure_count -1 means all four: two failed conditions keep it running, the actions' failures fail it."
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: 1, failure_count: -1, children: [Condition1, Action1, Condition2, Action2] }
mocks:
  Condition1: [failure]
  Action1: [{running: 1, then: failure}]
  Condition2: [failure]
  Action2: [{running: 1, then: failure}]
expect:
  status: failure
  statuses: [running, failure]
  ticked: { Condition1: 1, Condition2: 1, Action1: 2, Action2: 2 }

# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(SimpleParallelTest, ConditionsTrue).
# The actions take 100 ms and 300 ms and the test ticks every 200 ms: here they run for 1 and 2 ticks.
description: "With the default success_count (all), Parallel keeps running until the slower action ends; finished children are not ticked again."
inline:
  trees:
    Main:
      root:
        Parallel: [Condition1, Action1, Condition2, Action2]
mocks:
  Condition1: [success]
  Action1: [{running: 1, then: success}]
  Condition2: [success]
  Action2: [{running: 2, then: success}]
expect:
  status: success
  statuses: [running, running, success]
  ticked: { Condition1: 1, Condition2: 1, Action1: 2, Action2: 3 }
  halted: { Action1: 0, Action2: 0 }

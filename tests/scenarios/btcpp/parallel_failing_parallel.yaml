# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, FailingParallel).
# GoodTest takes 200 ms, BadTest 100 ms, SlowTest 300 ms; here a tick is 100 ms.
description: "success_count 1, failure_count 3: one failure does not stop it, the first success ends it and halts the slow child before it finishes."
tick_ms: 100
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: 1, failure_count: 3, children: [GoodTest, BadTest, SlowTest] }
mocks:
  GoodTest: [{running: 2, then: success}]
  BadTest: [{running: 1, then: {failure: BadTestFailed}}]
  SlowTest: [{running: 3, then: success}]
expect:
  status: success
  ticks: 3
  halted: { GoodTest: 0, BadTest: 0, SlowTest: 1 }
  blackboard: { last_failure: BadTestFailed }

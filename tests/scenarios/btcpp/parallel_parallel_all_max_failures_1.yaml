# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, ParallelAll), its first tree (max_failures="1").
# BadTest fails after 100 ms, GoodTest succeeds after 300 ms; here a tick is 100 ms.
description: "ParallelAll lets every child finish, then fails: one failure reaches max_failures 1."
tick_ms: 100
inline:
  trees:
    Main:
      root:
        ParallelAll:
          max_failures: 1
          children:
            - BadTest: { name: first }
            - GoodTest: { name: second }
            - GoodTest: { name: third }
mocks:
  BadTest: [{running: 1, then: failure}]
  GoodTest: [{running: 3, then: success}]
expect:
  status: failure
  ticks: 4
  ticked: { first: 2, second: 4, third: 4 }
  halted: { second: 0, third: 0 }

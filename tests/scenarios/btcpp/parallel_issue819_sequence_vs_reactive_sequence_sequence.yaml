# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, Issue819_SequenceVsReactiveSequence), its first tree.
description: "Under a Parallel, a Sequence whose Sleep runs does not tick its condition again on the second tick."
run_ticks: 2
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          failure_count: 1
          children:
            - Sequence: [{ TestCondition: { name: cond1 } }, { Sleep: { msec: 200 } }]
            - Sequence: [{ TestCondition: { name: cond2 } }, { Sleep: { msec: 200 } }]
mocks:
  TestCondition: [success]
expect:
  statuses: [running, running]
  ticked: { cond1: 1, cond2: 1 }

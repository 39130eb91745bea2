# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, Issue819_SequenceVsReactiveSequence), its second tree.
description: "Under a Parallel, a ReactiveSequence ticks its condition again on every tick while its Sleep runs."
run_ticks: 2
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          failure_count: 1
          children:
            - ReactiveSequence: [{ TestCondition: { name: cond1 } }, { Sleep: { msec: 200 } }]
            - ReactiveSequence: [{ TestCondition: { name: cond2 } }, { Sleep: { msec: 200 } }]
mocks:
  TestCondition: [success]
expect:
  statuses: [running, running]
  ticked: { cond1: 2, cond2: 2 }

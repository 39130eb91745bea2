# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST_F(ComplexParallelTest, ConditionsTrue).
# Left: 3 of [CondL1, ActL1 (100 ms), CondL2, ActL2 (200 ms)]; right: 1 of [CondR, ActR];
# root: 2 of [left, right]. The second tick comes after 200 ms: ActL1 is done, ActL2 not yet.
description: "Nested Parallels: the right one succeeds at once without starting its action, the left one on its third success; the root then halts ActL2."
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
  ActL1: [{running: 1, then: success}]
  CondL2: [success]
  ActL2: [{running: 2, then: success}]
  CondR: [success]
  ActR: [running]
expect:
  status: success
  statuses: [running, success]
  ticked: { CondL1: 1, CondL2: 1, CondR: 1, ActL1: 2 }
  calls: { ActR: 0 }
  halted: { ActL2: 1 }

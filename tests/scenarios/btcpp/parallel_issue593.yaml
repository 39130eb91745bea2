# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, Issue593).
description: "A child skipped by _skipIf is never ticked, and with success_count -1 it does not keep the Parallel from succeeding when the Sleep ends."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "test := true" }
          - Parallel:
              failure_count: 1
              success_count: -1
              children:
                - TestA: { _skipIf: "test == true" }
                - Sleep: { msec: 100 }
mocks:
  TestA: [success]
expect:
  status: success
  ticked: { TestA: 0 }

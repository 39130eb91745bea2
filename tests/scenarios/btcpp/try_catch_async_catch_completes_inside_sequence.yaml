# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, AsyncCatchCompletesInsideSequence).
description: "A Sequence keeps ticking a TryCatch whose catch child runs for five ticks; then both fail and TestA never runs."
inline:
  trees:
    Main:
      root:
        Sequence:
          - TryCatch: [AlwaysFailure, AsyncCleanup]
          - TestA
mocks:
  AsyncCleanup: [{running: 5, then: success}]
  TestA: [success]
expect:
  status: failure
  statuses: [running, running, running, running, running, failure]
  ticked: { AsyncCleanup: 6 }
  calls: { TestA: 0 }

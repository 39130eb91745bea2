# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchOnHalt_NotTriggeredWhenAlreadyInCatch).
# The test halts the tree after one tick; here a Timeout halts it on the second tick.
description: "Halted while the catch child runs: the catch child is halted, not started again."
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 10, child: { TryCatch: { catch_on_halt: true, children: [AlwaysFailure, RunningCatch] } } }
mocks:
  RunningCatch: [running]
expect:
  status: failure
  ticks: 2
  ticked: { RunningCatch: 1 }
  calls: { RunningCatch: 1 }
  halted: { RunningCatch: 1 }

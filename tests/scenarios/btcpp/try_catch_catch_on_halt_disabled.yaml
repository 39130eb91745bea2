# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchOnHalt_Disabled).
# The test halts the tree after one tick; here a Timeout halts it on the second tick.
description: "Halted while the try block runs (catch_on_halt false by default): the catch child does not run."
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 10, child: { TryCatch: [AlwaysRunning, CountCatch] } }
mocks:
  AlwaysRunning: [running]
  CountCatch: [success]
expect:
  status: failure
  ticks: 2
  halted: { AlwaysRunning: 1 }
  calls: { CountCatch: 0 }
  blackboard: { last_failure: Timeout }

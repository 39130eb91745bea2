# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchOnHalt_Enabled).
# The test halts the tree after one tick; here a Timeout halts it on the second tick.
description: "Halted while the try block runs with catch_on_halt: the catch child runs once during the halt."
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 10, child: { TryCatch: { catch_on_halt: true, children: [AlwaysRunning, CountCatch] } } }
mocks:
  AlwaysRunning: [running]
  CountCatch: [success]
expect:
  status: failure
  ticks: 2
  halted: { AlwaysRunning: 1 }
  calls: { CountCatch: 1 }
  order: [AlwaysRunning, CountCatch]
  blackboard: { last_failure: Timeout }

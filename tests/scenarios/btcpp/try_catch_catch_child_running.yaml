# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchChildRunning).
description: "A running catch child makes the node running until it finishes; then the node fails."
inline:
  trees:
    Main:
      root:
        TryCatch: [AlwaysFailure, RunningThenFailure]
mocks:
  RunningThenFailure: [{running: 1, then: failure}]
expect:
  status: failure
  statuses: [running, failure]
  ticked: { RunningThenFailure: 2 }

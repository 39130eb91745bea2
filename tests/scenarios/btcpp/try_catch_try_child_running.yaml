# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, TryChildRunning).
description: "A running try child makes the node running; it then succeeds without the catch child."
inline:
  trees:
    Main:
      root:
        TryCatch: [RunningThenSuccess, TestA]
mocks:
  RunningThenSuccess: [{running: 1, then: success}]
  TestA: [success]
expect:
  status: success
  statuses: [running, success]
  calls: { TestA: 0 }

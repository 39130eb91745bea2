# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionRunning).
description: "A running condition keeps the node running without starting a branch; when it succeeds the do branch runs once."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [RunningThenSuccess, TestA, TestB]
mocks:
  RunningThenSuccess: [{running: 1, then: success}]
  TestA: [success]
  TestB: [success]
expect:
  status: success
  statuses: [running, success]
  calls: { TestA: 1, TestB: 0 }

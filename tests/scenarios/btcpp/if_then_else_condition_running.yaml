# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ConditionRunning).
description: "A running condition keeps the node running without starting a branch; when it succeeds the then branch runs once."
inline:
  trees:
    Main:
      root:
        IfThenElse: [RunningThenSuccess, TestA, TestB]
mocks:
  RunningThenSuccess: [{running: 1, then: success}]
  TestA: [success]
  TestB: [success]
expect:
  status: success
  statuses: [running, success]
  calls: { TestA: 1, TestB: 0 }

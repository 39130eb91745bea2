# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ElseBranchFails).
description: "The else branch's failure is the node's, and the then branch does not run."
inline:
  trees:
    Main:
      root:
        IfThenElse: [AlwaysFailure, TestA, {TestFail: {}}]
mocks:
  TestFail: [{failure: ElseFailed}]
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }
  blackboard: { last_failure: ElseFailed }

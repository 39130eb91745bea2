# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ElseBranchFails).
description: "The else branch's failure is the node's, and the do branch does not run."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [AlwaysFailure, TestA, {TestFail: {}}]
mocks:
  TestFail: [{failure: ElseFailed}]
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }
  blackboard: { last_failure: ElseFailed }

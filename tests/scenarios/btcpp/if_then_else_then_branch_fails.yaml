# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ThenBranchFails).
description: "The then branch's failure is the node's, and the else branch does not run."
inline:
  trees:
    Main:
      root:
        IfThenElse: [AlwaysSuccess, {TestFail: {}}, TestA]
mocks:
  TestFail: [{failure: ThenFailed}]
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }
  blackboard: { last_failure: ThenFailed }

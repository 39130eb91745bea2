# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, DoBranchFails).
description: "The do branch's failure is the node's, and the else branch does not run."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [AlwaysSuccess, {TestFail: {}}, TestA]
mocks:
  TestFail: [{failure: DoFailed}]
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }
  blackboard: { last_failure: DoFailed }

# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionFalse_ElseBranch).
description: "A false condition runs the else branch and not the do branch."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [AlwaysFailure, TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  calls: { TestA: 0, TestB: 1 }

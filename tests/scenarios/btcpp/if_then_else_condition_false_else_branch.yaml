# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ConditionFalse_ElseBranch).
description: "A false condition runs the else branch and not the then branch."
inline:
  trees:
    Main:
      root:
        IfThenElse: [AlwaysFailure, TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  calls: { TestA: 0, TestB: 1 }

# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ConditionFalse_TwoChildren_ReturnsFailure).
description: "Without an else branch a false condition fails the node and the then branch does not run."
inline:
  trees:
    Main:
      root:
        IfThenElse: [AlwaysFailure, TestA]
mocks:
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }

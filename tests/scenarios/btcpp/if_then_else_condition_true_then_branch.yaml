# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, ConditionTrue_ThenBranch).
description: "A true condition runs the then branch and not the else branch."
inline:
  trees:
    Main:
      root:
        IfThenElse: [AlwaysSuccess, TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 0 }

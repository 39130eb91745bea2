# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionFalse_TwoChildren_ReturnsFailure).
description: "Without an else branch a false condition fails the node and the do branch does not run."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [AlwaysFailure, TestA]
mocks:
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 0 }

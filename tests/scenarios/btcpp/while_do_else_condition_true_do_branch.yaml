# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionTrue_DoBranch).
description: "A true condition runs the do branch and not the else branch."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [AlwaysSuccess, TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 0 }

# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, SecondChildFails_CatchExecuted).
description: "The second try child fails after the first succeeded: the catch child runs, the node fails."
inline:
  trees:
    Main:
      root:
        TryCatch: [TestA, AlwaysFailure, TestB]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: failure
  calls: { TestA: 1, TestB: 1 }
  order: [TestA, TestB]

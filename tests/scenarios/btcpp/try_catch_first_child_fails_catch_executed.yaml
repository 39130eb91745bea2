# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, FirstChildFails_CatchExecuted).
description: "The first try child fails: the rest of the try block is not run, the catch child is, and the node fails."
inline:
  trees:
    Main:
      root:
        TryCatch: [AlwaysFailure, TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: failure
  calls: { TestA: 0, TestB: 1 }

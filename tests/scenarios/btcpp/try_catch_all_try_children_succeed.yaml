# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, AllTryChildrenSucceed).
description: "Every try child succeeds: success, and the catch child never runs."
inline:
  trees:
    Main:
      root:
        TryCatch: [TestA, TestB, TestC]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 1, TestC: 0 }

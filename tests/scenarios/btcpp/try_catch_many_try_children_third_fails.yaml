# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, ManyTryChildren_ThirdFails).
description: "The third of three try children fails: the first two ran, then the catch child."
inline:
  trees:
    Main:
      root:
        TryCatch: [TestA, TestB, AlwaysFailure, TestC]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: failure
  calls: { TestA: 1, TestB: 1, TestC: 1 }
  order: [TestA, TestB, TestC]

# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, SingleTryChild_Success).
description: "One try child that succeeds: success, no catch."
inline:
  trees:
    Main:
      root:
        TryCatch: [TestA, TestB]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 0 }

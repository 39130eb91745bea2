# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, ReExecuteAfterSuccess).
# The test halts the tree and runs it again; here Repeat runs TryCatch twice.
description: "Run again after a success, the try block runs again and the catch child still never does."
inline:
  trees:
    Main:
      root:
        Repeat: { num_cycles: 2, child: { TryCatch: [TestA, TestB] } }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  calls: { TestA: 2, TestB: 0 }

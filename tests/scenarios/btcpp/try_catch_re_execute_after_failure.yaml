# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, ReExecuteAfterFailure).
# The test halts the tree and runs it again; here a retry runs TryCatch again.
description: "Run again after a failure that ran the catch child, a succeeding try block does not run it again."
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful: { num_attempts: 2, child: { TryCatch: [FailThenSucceed, TestA] } }
mocks:
  FailThenSucceed: [failure, success]
  TestA: [success]
expect:
  status: success
  calls: { FailThenSucceed: 2, TestA: 1 }

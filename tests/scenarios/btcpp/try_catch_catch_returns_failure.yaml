# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchReturnsFailure_NodeStillReturnsFAILURE).
# jamb also keeps the try block's failure reason (BehaviorTree.CPP has no reasons).
description: "A failing catch child: the node fails with the try block's reason."
inline:
  trees:
    Main:
      root:
        TryCatch: [AlwaysFailure, { Fail: { reason: CleanupFailed } }]
mocks:
  TestA: [success]
expect:
  status: failure
  blackboard: { last_failure: AlwaysFailure }

# Ported from BehaviorTree.CPP tests/gtest_try_catch.cpp, TEST_F(TryCatchTest, CatchReturnsSuccess_NodeStillReturnsFAILURE).
description: "A succeeding catch child: the node still fails."
inline:
  trees:
    Main:
      root:
        TryCatch: [AlwaysFailure, AlwaysSuccess]
mocks:
  TestA: [success]
expect:
  status: failure
  ticks: 1

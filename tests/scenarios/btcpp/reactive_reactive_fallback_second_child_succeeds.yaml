# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveFallback_SecondChildSucceeds).
description: "The second child succeeding after the first fails makes the reactive fallback succeed."
inline:
  trees:
    Main:
      root:
        ReactiveFallback: [AlwaysFailure, TestA]
mocks:
  TestA: [success]
expect:
  status: success
  ticked: { TestA: 1 }

# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveFallback_FirstChildSucceeds).
description: "A succeeding first child makes the reactive fallback succeed before the second is ticked."
inline:
  trees:
    Main:
      root:
        ReactiveFallback: [AlwaysSuccess, TestA]
mocks:
  TestA: [success]
expect:
  status: success
  ticked: { TestA: 0 }

# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveFallback_AllChildrenFail).
description: "Three failing children fail the reactive fallback in one tick."
inline:
  trees:
    Main:
      root:
        ReactiveFallback: [AlwaysFailure, AlwaysFailure, AlwaysFailure]
expect:
  status: failure
  ticks: 1

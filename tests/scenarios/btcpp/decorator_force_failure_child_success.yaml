# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, ForceFailure_ChildSuccess).
description: "ForceFailure fails when its child succeeds."
inline:
  trees:
    Main:
      root:
        ForceFailure: AlwaysSuccess
expect:
  status: failure
  ticks: 1

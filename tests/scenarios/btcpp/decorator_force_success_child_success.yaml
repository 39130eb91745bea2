# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, ForceSuccess_ChildSuccess).
description: "ForceSuccess succeeds when its child succeeds."
inline:
  trees:
    Main:
      root:
        ForceSuccess: AlwaysSuccess
expect:
  status: success
  ticks: 1

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, ForceSuccess_ChildFailure).
description: "ForceSuccess succeeds when its child fails."
inline:
  trees:
    Main:
      root:
        ForceSuccess: AlwaysFailure
expect:
  status: success
  ticks: 1

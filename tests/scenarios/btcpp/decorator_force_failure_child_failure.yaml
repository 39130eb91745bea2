# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, ForceFailure_ChildFailure).
description: "ForceFailure fails when its child fails."
inline:
  trees:
    Main:
      root:
        ForceFailure: AlwaysFailure
expect:
  status: failure
  ticks: 1

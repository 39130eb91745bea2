# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, Inverter_ChildFailure).
description: "Inverter succeeds when its child fails."
inline:
  trees:
    Main:
      root:
        Inverter: AlwaysFailure
expect:
  status: success
  ticks: 1

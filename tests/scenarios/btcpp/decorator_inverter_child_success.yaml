# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, Inverter_ChildSuccess).
description: "Inverter fails when its child succeeds."
inline:
  trees:
    Main:
      root:
        Inverter: AlwaysSuccess
expect:
  status: failure
  ticks: 1

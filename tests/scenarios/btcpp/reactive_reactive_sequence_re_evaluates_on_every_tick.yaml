# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveSequence_ReEvaluatesOnEveryTick).
description: "The condition is ticked again on every tick while the Sleep after it runs."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - CountingCondition
          - Sleep: { msec: 50 }
mocks:
  CountingCondition: [success]
expect:
  status: success
  ticked: { CountingCondition: 6 }

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, Inverter_InSequence).
description: "An inverted failure lets the Sequence go on to its next child and succeed."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Inverter: AlwaysFailure
          - TestA
mocks:
  TestA: [success]
expect:
  status: success
  calls: { TestA: 1 }

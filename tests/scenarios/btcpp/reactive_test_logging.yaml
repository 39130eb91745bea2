# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, TestLogging).
description: "Every tick while the Sleep runs re-ticks and re-succeeds the children before it."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - TestA: { name: testA }
          - AlwaysSuccess: { name: success }
          - Sleep: { msec: 100 }
mocks:
  TestA: [success]
expect:
  status: success
  ticked: { testA: 11, success: 11 }
  steps: 11

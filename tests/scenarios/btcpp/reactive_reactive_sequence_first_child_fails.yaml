# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveSequence_FirstChildFails).
description: "A failing first child fails the reactive sequence before the second is ticked."
inline:
  trees:
    Main:
      root:
        ReactiveSequence: [AlwaysFailure, TestA]
mocks:
  TestA: [success]
expect:
  status: failure
  ticked: { TestA: 0 }

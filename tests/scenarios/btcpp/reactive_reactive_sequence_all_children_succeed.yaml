# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveSequence_AllChildrenSucceed).
description: "Three succeeding children make the reactive sequence succeed, each ticked once."
inline:
  trees:
    Main:
      root:
        ReactiveSequence: [TestA, TestB, TestC]
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  ticked: { TestA: 1, TestB: 1, TestC: 1 }
  ticks: 1

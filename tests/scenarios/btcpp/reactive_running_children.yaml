# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, RunningChildren).
# The test steps with tickExactlyOnce until the tree completes.
tick_mode: exactly_once
description: "The reactive sequence re-ticks its first child each tick while the async sequence yields after each of its children."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Sequence: { name: first, children: [TestA, TestB, TestC] }
          - AsyncSequence: { name: second, children: [TestD, TestE, TestF] }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
  TestD: [success]
  TestE: [success]
  TestF: [success]
expect:
  status: success
  step_statuses: [running, running, success]
  ticked: { TestA: 3, TestB: 3, TestC: 3, TestD: 1, TestE: 1, TestF: 1 }

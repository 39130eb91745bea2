# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Issue533).
description: "Each tick runs the one child whose _skipIf is false; its _onSuccess picks the next one for the following tick (C, then B, then A)."
run_ticks: 3
blackboard: { A: 3 }
inline:
  trees:
    Main:
      root:
        Sequence:
          - TestA: { _skipIf: "A!=1" }
          - TestB: { _skipIf: "A!=2", _onSuccess: "A=1" }
          - TestC: { _skipIf: "A!=3", _onSuccess: "A=2" }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  statuses: [success, success, success]
  calls: { TestA: 1, TestB: 1, TestC: 1 }
  order: [TestC, TestB, TestA]
  blackboard: { A: 1 }

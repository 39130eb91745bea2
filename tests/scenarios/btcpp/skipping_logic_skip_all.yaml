# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, SkipAll).
description: "A Sequence whose children are all skipped by _skipIf is skipped, and none of them is ticked."
blackboard: { A: 1 }
inline:
  trees:
    Main:
      root:
        Sequence:
          - TestA: { _skipIf: "A==1" }
          - TestB: { _skipIf: "A<2" }
          - TestC: { _skipIf: "A>0" }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: skipped
  ticked: { TestA: 0, TestB: 0, TestC: 0 }

# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, SkipSubtree).
description: "A subtree call with a true _skipIf is skipped without running the subtree."
blackboard: { A: 1 }
inline:
  main: main
  trees:
    main:
      root:
        Sequence:
          - TestA
          - Script: { code: " data:=true " }
          - SubTree: { id: sub, _skipIf: "data" }
    sub:
      root: TestB
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  ticked: { TestA: 1, TestB: 0 }

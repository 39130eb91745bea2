# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, WhileSkip), its second tree.
description: "With _while false TestB is skipped, never ticked, and the Sequences around it succeed."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: " doit:=false " }
          - Sequence:
              - TestB: { _while: "doit" }
mocks:
  TestB: [success]
expect:
  status: success
  ticked: { TestB: 0 }

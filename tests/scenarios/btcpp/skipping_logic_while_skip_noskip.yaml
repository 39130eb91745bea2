# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, WhileSkip), its first tree.
description: "With _while true TestA runs once, and the Sequences around it succeed."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: " doit:=true " }
          - Sequence:
              - TestA: { _while: "doit" }
mocks:
  TestA: [success]
expect:
  status: success
  ticked: { TestA: 1 }

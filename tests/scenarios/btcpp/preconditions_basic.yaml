# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Basic).
description: "A true _successIf succeeds without ticking the node, a true _failureIf fails without ticking it; false ones let the node run."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1" }
          - TestA: { _successIf: "A==1" }
          - TestB: { _successIf: "A==2" }
          - Fallback:
              - TestC: { _failureIf: "A==1" }
              - TestD: { _failureIf: "A!=1" }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
  TestD: [success]
expect:
  status: success
  ticked: { TestA: 0, TestB: 1, TestC: 0, TestD: 1 }

# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, Sequence).
description: "Of _successIf, _failureIf and _skipIf only the true one decides: TestA is skipped, not ticked, and the Sequence goes on to TestB."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1" }
          - TestA: { _successIf: "A==2", _failureIf: "A!=1", _skipIf: "A==1" }
          - TestB
mocks:
  TestA: [success]
  TestB: [success]
expect:
  status: success
  ticked: { TestA: 0, TestB: 1 }

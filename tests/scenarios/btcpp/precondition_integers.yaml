# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(PreconditionsDecorator, Integers).
description: "Precondition ticks its child when the integer comparison holds, else returns its else status."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1; B:=1; C:=3" }
          - Precondition: { if: "A==B", else: FAILURE, child: TestA }
          - Precondition: { if: "A==C", else: SUCCESS, child: TestB }
          - Precondition: { if: "A!=C", else: FAILURE, child: TestC }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 0, TestC: 1 }

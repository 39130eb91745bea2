# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(PreconditionsDecorator, DoubleEquals).
description: "The same with real numbers: 1.1 equals 1.0 + 0.1."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: " A:=1.1; B:=(1.0+0.1); C:= 2.0 " }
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

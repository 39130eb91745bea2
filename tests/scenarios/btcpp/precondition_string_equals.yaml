# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(PreconditionsDecorator, StringEquals).
description: "The same with strings."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:='hello'" }
          - Script: { code: "B:='world'" }
          - Script: { code: "C:='world'" }
          - Precondition: { if: " A==B ", else: SUCCESS, child: TestA }
          - Precondition: { if: " B==C ", else: FAILURE, child: TestB }
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  calls: { TestA: 0, TestB: 1 }

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, KeepRunningUntilFailure).
description: "KeepRunningUntilFailure is running while its child succeeds and fails on the child's first failure, one child tick per root tick."
inline:
  trees:
    Main:
      root:
        KeepRunningUntilFailure: SuccessThenFail
mocks:
  SuccessThenFail: [success, success, failure]
expect:
  status: failure
  statuses: [running, running, failure]
  ticked: { SuccessThenFail: 3 }

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, RunOnce).
description: "Run five times, RunOnce ticks its child only the first time (then it is skipped) while the Sequence still succeeds each time."
run_ticks: 5
inline:
  trees:
    Main:
      root:
        Sequence:
          - RunOnce: TestA
          - TestB
mocks:
  TestA: [success]
  TestB: [success]
expect:
  statuses: [success, success, success, success, success]
  calls: { TestA: 1, TestB: 5 }

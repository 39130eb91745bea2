# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Issue615_NoSkipWhenRunning_A).
# The test sets `check` between ticks; here Stepper sets it at the start of each tick.
description: "_skipIf is checked only while the node is idle: once KeepRunningUntilFailure runs, `check` turning true does not skip it."
run_ticks: 3
blackboard: { check: false }
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - KeepRunningUntilFailure: { _skipIf: "check == true", child: AlwaysSuccess }
mocks:
  Stepper: [{script: "true"}, {script: "check = true"}]
expect:
  statuses: [running, running, running]
  blackboard: { check: true }

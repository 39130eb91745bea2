# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Issue615_NoSkipWhenRunning_B).
# The test sets `check` between ticks; here Stepper sets it at the start of each tick, so the
# root is a ReactiveSequence: it succeeds when KeepRunning is skipped and runs while it runs.
description: "Skipped while `check` is false, KeepRunning starts when it turns true and is not skipped when it turns false again while running."
run_ticks: 3
blackboard: { check: false }
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - KeepRunning: { _skipIf: "check==false" }
mocks:
  Stepper: [{script: "true"}, {script: "check = true"}, {script: "check = false; true"}]
  KeepRunning: [running]
expect:
  statuses: [success, running, running]
  calls: { KeepRunning: 1 }
  ticked: { KeepRunning: 2 }
  halted: { KeepRunning: 0 }

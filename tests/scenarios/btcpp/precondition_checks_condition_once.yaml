# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(PreconditionsDecorator, ChecksConditionOnce).
description: "Once the child runs, the condition is not checked again: A changing does not stop it."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - Sequence:
              - Script: { code: "A:=0" }
              - Script: { code: "B:=0" }
              - Precondition:
                  if: " A==0 "
                  else: FAILURE
                  child: { KeepRunning: { _while: "B==0" } }
mocks:
  # Stepper sets the blackboard before the rest on each tick, as the test does between ticks.
  Stepper: [{script: "true"}, {script: "A := 1"}, {script: "B := 1"}]
  KeepRunning: [running]
expect:
  status: success
  statuses: [running, running, success]
  calls: { KeepRunning: 1 }
  halted: { KeepRunning: 1 }

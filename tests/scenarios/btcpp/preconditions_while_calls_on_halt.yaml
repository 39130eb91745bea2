# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, WhileCallsOnHalt).
# The test sets A between ticks; here Stepper sets it at the start of the second tick, and
# the root ReactiveSequence succeeds when the inner Sequence is skipped.
description: "_while turning false halts the running node, skips it and runs its _onHalted."
blackboard: { A: 1, B: 0 }
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - Sequence:
              - KeepRunning: { _while: "A==1", _onHalted: "B=69" }
mocks:
  Stepper: [{script: "true"}, {script: "A = 0"}]
  KeepRunning: [running]
expect:
  status: success
  statuses: [running, success]
  halted: { KeepRunning: 1 }
  blackboard: { B: 69 }

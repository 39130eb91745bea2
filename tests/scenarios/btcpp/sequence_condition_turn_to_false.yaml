# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(SimpleSequenceTest, ConditionTurnToFalse).
run_ticks: 2
description: "A false condition fails the sequence on every tick; the action never starts."
inline:
  trees:
    Main:
      root:
        Sequence: [Condition, Action]
mocks:
  Condition: [failure]
  Action: [{running: 10, then: success}]
expect:
  status: failure
  step_statuses: [failure, failure]
  calls: { Condition: 2, Action: 0 }

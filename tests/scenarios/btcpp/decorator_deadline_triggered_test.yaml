# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(DeadlineTest, DeadlineTriggeredTest).
# A 100 ms Timeout over a 150 ms action, ticked again after 170 ms: here a tick is 170 ms.
description: "The deadline passes while the action runs: the Timeout halts it and fails."
tick_ms: 170
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 100, child: Action }
mocks:
  Action: [{running: 20, then: success}]
expect:
  status: failure
  statuses: [running, failure]
  ticked: { Action: 1 }
  halted: { Action: 1 }
  blackboard: { last_failure: Timeout }

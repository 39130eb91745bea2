# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(DeadlineTest, DeadlineNotTriggeredTest).
# A 100 ms Timeout over a 30 ms action, ticked again after 50 ms: here a tick is 50 ms.
description: "The action ends before the deadline: the Timeout succeeds with it and halts nothing."
tick_ms: 50
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 100, child: Action }
mocks:
  Action: [{running: 1, then: success}]
expect:
  status: success
  statuses: [running, success]
  halted: { Action: 0 }

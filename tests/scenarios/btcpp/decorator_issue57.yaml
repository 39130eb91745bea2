# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(TimeoutAndRetry, Issue57).
# The test ticks a 9 ms Timeout over a 1000-attempt retry of a failing action for 2 s and
# checks every tick returns a status; here a tick is 1 ms.
description: "A RetryUntilSuccessful of an always-failing action gives the tick back between attempts, so the Timeout above it fires after 9 ms."
tick_ms: 1
inline:
  trees:
    Main:
      root:
        Timeout:
          msec: 9
          child: { RetryUntilSuccessful: { num_attempts: 1000, child: Action } }
mocks:
  Action: [failure]
expect:
  status: failure
  ticks: { min: 9, max: 11 }
  blackboard: { last_failure: Timeout }

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(TimeoutAndRetry, Issue57).
# The test ticks a 9 ms Timeout over a 1000-attempt retry of a failing action for 2 s and
# checks every tick returns a status; here a step is 1 ms. The retry yields after each
# attempt, and the step re-ticks it at once (BehaviorTree.CPP's tickOnce), so all 1000
# attempts are made at the same time, before the Timeout's 9 ms are up.
description: "A RetryUntilSuccessful of an always-failing action yields between attempts; re-ticked at once, it runs out of attempts within one step, before the Timeout above it fires."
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
  steps: 1
  ticks: 1000
  calls: { Action: 1000 }
  blackboard: { last_failure: MockFailure }

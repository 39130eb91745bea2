# Ported from BehaviorTree.CPP tests/gtest_parallel.cpp, TEST(Parallel, PauseWithRetry).
# The test measures wall time (done after about 150 ms, all after about 300 ms); here time is
# virtual, 10 ms a tick, so the Sleeps end after 15 ticks each.
description: "A RetryUntilSuccessful over AlwaysFailure keeps retrying while `paused`; when the first branch clears it, _while halts the retry (its _onHalted sets done) and skips it, and the Parallel succeeds when the second Sleep ends."
inline:
  trees:
    Main:
      root:
        Parallel:
          - Sequence:
              - Sleep: { msec: 150 }
              - Script: { code: "paused := false" }
              - Sleep: { msec: 150 }
          - Sequence:
              - Script: { code: "paused := true; done := false" }
              - RetryUntilSuccessful:
                  _while: "paused"
                  _onHalted: "done = true"
                  num_attempts: -1
                  child: AlwaysFailure
expect:
  status: success
  # The retry yields after every attempt and is re-ticked at once, up to 1000 times a
  # step (BehaviorTree.CPP spins the same way until its Sleeps' timers fire): count steps.
  steps: { min: 30, max: 33 }
  blackboard: { paused: false, done: true }

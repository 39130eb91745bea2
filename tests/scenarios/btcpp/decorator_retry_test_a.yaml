# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(RetryTest, RetryTestA).
# The test ticks the same RetryUntilSuccessful twice, the action failing, then succeeding;
# here a Repeat runs it twice and a Fallback counts its failures.
description: "RetryUntilSuccessful (3 attempts) fails after three failures; run again it starts counting anew and succeeds on one success."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            Fallback:
              - RetryUntilSuccessful: { num_attempts: 3, child: Action }
              - Script: { code: "retry_failed += 1" }
blackboard: { retry_failed: 0 }
mocks:
  Action: [failure, failure, failure, success]
expect:
  status: success
  calls: { Action: 4 }
  blackboard: { retry_failed: 1 }

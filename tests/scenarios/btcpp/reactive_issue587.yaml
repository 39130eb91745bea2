# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, Issue587).
description: "A retry skipped once its child succeeded does not run that child again while the second retry runs out."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "test := false" }
          - ReactiveSequence:
              - RetryUntilSuccessful:
                  name: Retry 1
                  num_attempts: -1
                  _skipIf: "test "
                  child: { TestA: { name: Success 1, _onSuccess: "test = true" } }
              - RetryUntilSuccessful:
                  name: Retry 2
                  num_attempts: 5
                  child: { AlwaysFailure: { name: Failure 2 } }
mocks:
  TestA: [success]
expect:
  status: failure
  calls: { TestA: 1, Failure 2: 5 }
  steps: 1
  ticks: 5

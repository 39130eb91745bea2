# Ported from BehaviorTree.CPP tests/gtest_postconditions.cpp, TEST(PostConditions, Issue539).
description: "_onFailure and _post run once for each of the five failed attempts of a RetryUntilSuccessful."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "x:=0; y:=0" }
          - RetryUntilSuccessful:
              num_attempts: 5
              child: { AlwaysFailure: { _onFailure: "x  += 1", _post: "y  += 1" } }
expect:
  status: failure
  blackboard: { x: 5, y: 5 }

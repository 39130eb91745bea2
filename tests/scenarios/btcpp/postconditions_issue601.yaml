# Ported from BehaviorTree.CPP tests/gtest_postconditions.cpp, TEST(PostConditions, Issue601).
description: "A Sleep halted by its Parallel's failure runs _onHalted and not _post."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "test := 'start'" }
          - Parallel:
              failure_count: 1
              success_count: -1
              children:
                - Sleep: { msec: 1000, _onHalted: "test = 'halted'", _post: "test = 'post'" }
                - AlwaysFailure
expect:
  status: failure
  ticks: 1
  blackboard: { test: halted }

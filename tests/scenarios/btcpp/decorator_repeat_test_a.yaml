# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(RepeatTest, RepeatTestA).
# The test ticks the same Repeat twice, the action failing, then succeeding; here a Repeat
# runs it twice and a Fallback counts its failures.
description: "Repeat (3 cycles) fails on its child's first failure; run again it runs its child three times."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            Fallback:
              - Repeat: { num_cycles: 3, child: Action }
              - Script: { code: "repeat_failed += 1" }
blackboard: { repeat_failed: 0 }
mocks:
  Action: [failure, success]
expect:
  status: success
  calls: { Action: 4 }
  blackboard: { repeat_failed: 1 }

# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST_F(RepeatTestAsync, RepeatTestAsync).
# The test ticks the same Repeat twice, the 20 ms action succeeding, then failing; here a
# Repeat runs it twice and a Fallback counts its failures. The action runs for one tick.
description: "Repeat (3 cycles) over a running action succeeds after three successes; run again it starts counting anew and fails on the first failure."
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
  Action:
    - {running: 1, then: success}
    - {running: 1, then: success}
    - {running: 1, then: success}
    - {running: 1, then: failure}
expect:
  status: success
  calls: { Action: 4 }
  blackboard: { repeat_failed: 1 }

# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, SkippedSequence).
# The test sets `skip` to true, false, true, false before each run; here the Sequence's own
# _failureIf (always false) flips it as each tick begins.
description: "A Sequence whose only child is skipped is skipped; run again with the child not skipped it succeeds, and so on in turn."
run_ticks: 4
blackboard: { skip: false }
inline:
  trees:
    Main:
      root:
        Sequence:
          _failureIf: "skip = !skip; false"
          children:
            - AlwaysSuccess: { _skipIf: "skip" }
expect:
  statuses: [skipped, success, skipped, success]

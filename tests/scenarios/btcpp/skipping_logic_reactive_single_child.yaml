# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, ReactiveSingleChild).
# The test only checks that the run ends; here it also checks how.
description: "A ReactiveSequence whose only child is skipped ends at once, skipped."
blackboard: { flag: true }
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - AlwaysSuccess: { _skipIf: "flag" }
expect:
  status: skipped
  ticks: 1

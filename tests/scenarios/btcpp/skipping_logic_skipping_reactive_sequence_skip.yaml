# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, SkippingReactiveSequence), its second tree.
# The test runs the tree to its end three times; here the action runs for two ticks and the
# root is ticked nine times.
description: "A ReactiveSequence re-checks _skipIf on every tick: TestB is skipped (value 10) on each of the nine ticks and never ticked, while the action still runs."
run_ticks: 9
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Script: { code: " value:=10 " }
          - TestB: { _skipIf: "value < 25" }
          - AsyncActionTest
mocks:
  TestB: [success]
  AsyncActionTest: [{running: 2, then: success}]
expect:
  statuses: [running, running, success, running, running, success, running, running, success]
  calls: { AsyncActionTest: 3 }
  ticked: { TestB: 0 }

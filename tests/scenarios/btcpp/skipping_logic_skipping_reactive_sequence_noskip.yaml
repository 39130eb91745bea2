# Ported from BehaviorTree.CPP tests/gtest_skipping.cpp, TEST(SkippingLogic, SkippingReactiveSequence), its first tree.
# The test runs the tree to its end three times; here the action runs for two ticks and the
# root is ticked nine times.
description: "A ReactiveSequence re-checks _skipIf on every tick: TestA is not skipped (value 50) and is ticked again on each of the nine ticks."
run_ticks: 9
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Script: { code: " value:=50 " }
          - TestA: { _skipIf: "value < 25" }
          - AsyncActionTest
mocks:
  TestA: [success]
  AsyncActionTest: [{running: 2, then: success}]
expect:
  statuses: [running, running, success, running, running, success, running, running, success]
  calls: { AsyncActionTest: 3 }
  ticked: { TestA: 9 }

# Ported from BehaviorTree.CPP tests/gtest_reactive.cpp, TEST(Reactive, ReactiveSequence_HaltOnConditionChange).
run_ticks: 3
description: "A condition turning false halts the running action and fails the reactive sequence."
inline:
  trees:
    Main:
      root:
        ReactiveSequence: [DynamicCondition, TrackingAction]
mocks:
  DynamicCondition: [success, success, failure]
  TrackingAction: [running]
expect:
  status: failure
  step_statuses: [running, running, failure]
  ticked: { TrackingAction: 2 }
  halted: { TrackingAction: 1 }

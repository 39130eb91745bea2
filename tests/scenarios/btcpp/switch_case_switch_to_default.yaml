# Ported from BehaviorTree.CPP tests/gtest_switch.cpp, TEST_F(SwitchTest, CaseSwitchToDefault).
# AsyncActionTest (200 ms) is a mock running for one tick; the test's sleeps are ticks.
description: "my_var changes from '1' to '' while action_1 runs: the next tick halts it and runs the default (the switch is not reactive between ticks)."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - Switch2:
              name: simple_switch
              variable: "{my_var}"
              case_1: "1"
              case_2: "42"
              children: [action_1, action_42, action_default]
mocks:
  # Stepper sets the blackboard before the switch on each tick, as the test does between ticks.
  Stepper: [{script: "my_var := '1'"}, {script: "true"}, {script: "my_var := ''"}, {script: "true"}]
  action_1: [running]
  action_42: [{running: 1, then: success}]
  action_default: [{running: 1, then: success}]
expect:
  status: success
  statuses: [running, running, running, success]
  calls: { action_1: 1, action_42: 0, action_default: 1 }
  halted: { action_1: 1 }

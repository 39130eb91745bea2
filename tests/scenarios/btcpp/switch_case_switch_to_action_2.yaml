# Ported from BehaviorTree.CPP tests/gtest_switch.cpp, TEST_F(SwitchTest, CaseSwitchToAction2).
# AsyncActionTest (200 ms) is a mock running for one tick; the test's sleeps are ticks.
description: "my_var changes from '1' to '42' while action_1 runs: action_1 is halted and action_42 runs."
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
  Stepper: [{script: "my_var := '1'"}, {script: "my_var := '42'"}, {script: "true"}]
  action_1: [running]
  action_42: [{running: 1, then: success}]
  action_default: [{running: 1, then: success}]
expect:
  status: success
  statuses: [running, running, success]
  calls: { action_1: 1, action_42: 1, action_default: 0 }
  halted: { action_1: 1 }

# Ported from BehaviorTree.CPP tests/gtest_switch.cpp, TEST_F(SwitchTest, Case2).
# AsyncActionTest (200 ms) is a mock running for one tick; the test's sleeps are ticks.
description: "my_var '42' selects case_2."
inline:
  trees:
    Main:
      root:
        Switch2:
          name: simple_switch
          variable: "{my_var}"
          case_1: "1"
          case_2: "42"
          children: [action_1, action_42, action_default]
blackboard: { my_var: "42" }
mocks:
  action_1: [{running: 1, then: success}]
  action_42: [{running: 1, then: success}]
  action_default: [{running: 1, then: success}]
expect:
  status: success
  statuses: [running, success]
  calls: { action_1: 0, action_42: 1, action_default: 0 }

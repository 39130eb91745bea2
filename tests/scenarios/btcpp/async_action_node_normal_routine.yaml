# Ported from BehaviorTree.CPP tests/gtest_async_action_node.cpp, TEST_P(NodeStatusFixture, normal_routine).
# The test runs once with SUCCESS and once with FAILURE; here one action of each, the failing one inverted.
description: "An async action's final status, success or failure, is what its parent gets once it stops running."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Inverter: { child: FailingAction }
          - SucceedingAction
mocks:
  FailingAction: [{running: 1, then: failure}]
  SucceedingAction: [{running: 1, then: success}]
expect:
  status: success
  step_statuses: [running, running, success]
  calls: { FailingAction: 1, SucceedingAction: 1 }

# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, ScriptedReturnStatusFromJson).
description: "The mock's status comes from its script over the blackboard, and the failure script runs."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "mock_should_fail := true" }
          - AlwaysSuccess: { name: action_A }
mocks:
  action_A:
    - status_script: "(mock_should_fail == true) ? FAILURE : SUCCESS"
      success_script: "branch := 'success'"
      failure_script: "branch := 'failure'"
expect:
  status: failure
  blackboard: { branch: failure }

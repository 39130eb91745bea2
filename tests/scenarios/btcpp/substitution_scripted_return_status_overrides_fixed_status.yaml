# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, ScriptedReturnStatusOverridesFixedStatus).
description: "A status script decides the mock's status whatever the replaced node would return."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "mock_should_fail := true" }
          - AlwaysSuccess: { name: action_A }
mocks:
  action_A: [{status_script: "(mock_should_fail == true) ? FAILURE : SUCCESS", failure_script: "branch := 'failure'"}]
expect:
  status: failure
  blackboard: { branch: failure }

# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, ScriptedReturnStatusAsyncSubstitution).
description: "A mock that runs a while before its status script decides: the tree finishes with that status."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "mock_should_fail := false" }
          - AlwaysSuccess: { name: action_A }
# async_delay 50 ms: running for 5 ticks of 10 ms.
mocks:
  action_A: [{running: 5, then: {status_script: "(mock_should_fail == true) ? FAILURE : SUCCESS"}}]
expect:
  status: success
  steps: 6

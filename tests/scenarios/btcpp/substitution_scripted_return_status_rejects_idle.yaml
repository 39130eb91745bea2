# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, ScriptedReturnStatusRejectsIdle).
description: "A status script that evaluates to IDLE is an error (the test expects an exception): the mock fails with ScriptError."
inline:
  trees:
    Main:
      root:
        AlwaysSuccess: { name: action_A }
mocks:
  action_A: [{status_script: "IDLE"}]
expect:
  status: failure
  blackboard: { last_failure: ScriptError }

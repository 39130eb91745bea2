# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, Issue653_SetBlackboard).
# The test's Assert node is a ScriptCondition here.
description: SetBlackboard inside a subtree writes the parent's entry through the remapped port.
inline:
  main: MainTree
  trees:
    Init:
      ports: { test: { type: any } }
      root:
        SetBlackboard: { output_key: test, value: true }
    MainTree:
      root:
        Sequence:
          - Init: { test: "{test}" }
          - ScriptCondition: { code: "test" }
expect:
  status: success
  blackboard: { test: true }

# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, ScriptRemap).
# jamb declares the subtree's port; BehaviorTree.CPP takes it from the call site.
description: A script inside a subtree writes the parent's entry through the remapped port.
inline:
  main: MainTree
  trees:
    mySubtree:
      ports: { value: { type: any } }
      root:
        Script: { code: "value:=1" }
    MainTree:
      root:
        Sequence:
          - Script: { code: "value:=0" }
          - SubTree: { id: mySubtree, value: "{value}" }
expect:
  status: success
  blackboard: { value: 1 }

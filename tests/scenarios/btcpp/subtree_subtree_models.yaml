# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreeModels).
# The test's <TreeNodesModel> ports are the subtree's `ports:` here.
description: "Subtree port defaults: a literal default for an unbound input, and an output that defaults to the parent entry {output}."
inline:
  main: MainTree
  trees:
    MySub:
      ports:
        in_value: { type: int, default: 42 }
        in_name: { type: string }
        out_result: { type: int, direction: output, default: "{output}" }
        out_state: { type: string, direction: output }
      root:
        Sequence:
          - ScriptCondition: { code: "in_name=='john' && in_value==42" }
          - Script: { code: "out_result:=69; out_state:='ACTIVE'" }
    MainTree:
      root:
        Sequence:
          - Script: { code: "my_name:= 'john' " }
          - MySub: { in_name: "{my_name}", out_state: "{my_state}" }
          - ScriptCondition: { code: " output==69 && my_state=='ACTIVE' " }
expect:
  status: success
  blackboard: { output: 69, my_state: ACTIVE }

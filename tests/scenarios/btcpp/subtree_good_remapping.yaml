# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, GoodRemapping).
# CopyPorts is a tree with the test node's ports; SaySomething is a mock.
description: An input and an output remapped through two subtree levels carry the value in and out.
inline:
  main: MainTree
  trees:
    # BehaviorTree.CPP's CopyPorts (string in, string out) as a tree.
    CopyPorts:
      ports:
        in: { type: string }
        out: { type: string, direction: output }
      root:
        Script: { code: "out := in" }
    CopySubtree:
      ports:
        in_arg: { type: string }
        out_arg: { type: string, direction: output }
      root:
        CopyPorts: { in: "{in_arg}", out: "{out_arg}" }
    MainTree:
      root:
        Sequence:
          - Script: { code: " thoughts = 'hello' " }
          - SubTree: { id: CopySubtree, in_arg: "{thoughts}", out_arg: "{greetings}" }
          - SaySomething: { message: "{greetings}" }
mocks:
  SaySomething: [{ script: "greetings == 'hello'" }]
expect:
  status: success
  calls: { SaySomething: 1 }
  blackboard: { greetings: hello }

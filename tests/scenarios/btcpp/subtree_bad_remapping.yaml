# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, BadRemapping).
# The test's two trees are the two branches here; each must fail (BehaviorTree.CPP throws,
# jamb fails the node that reads the missing entry).
description: A subtree input or output left unmapped fails the run where its value is missing.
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
    BadIn:
      root:
        Sequence:
          - Script: { code: " thoughts='hello' " }
          - SubTree: { id: CopySubtree, out_arg: "{greetings}" }
          - SaySomething: { message: "{greetings}" }
    BadOut:
      root:
        Sequence:
          - Script: { code: " thoughts='hello' " }
          - SubTree: { id: CopySubtree, in_arg: "{thoughts}" }
          - SaySomething: { message: "{greetings}" }
    MainTree:
      root:
        Sequence:
          - Inverter: BadIn
          - Inverter: BadOut
mocks:
  SaySomething: [{ script: "greetings == 'hello'" }]
expect:
  status: success
  calls: { SaySomething: 1 }

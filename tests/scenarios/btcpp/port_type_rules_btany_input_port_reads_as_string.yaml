# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, BTAny_InputPort_ReadsAsString).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "An untyped input reads an int entry, which a script turns into the text '42'."
inline:
  main: Main
  trees:
    NodeWithIntPorts:
      ports: { input: { type: int }, output: { type: int, direction: output } }
      root: { Script: { code: "output := input * 2" } }
    GetAnyAsString:
      ports: { input: { type: any }, result: { type: string, direction: output } }
      root: { Script: { code: "result := input .. ''" } }
    Main:
      root:
        Sequence:
          - NodeWithIntPorts: { input: "21", output: "{value}" }
          - GetAnyAsString: { input: "{value}", result: "{result}" }
expect:
  status: success
  blackboard: { result: "42" }

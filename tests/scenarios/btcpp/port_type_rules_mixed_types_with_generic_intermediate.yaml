# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, MixedTypesWithGenericIntermediate).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "typed -> untyped -> typed on one entry loads and runs."
inline:
  main: Main
  trees:
    NodeWithIntPorts:
      ports: { input: { type: int }, output: { type: int, direction: output } }
      root: { Script: { code: "output := input * 2" } }
    NodeWithGenericPorts:
      ports: { input: { type: any }, output: { type: any, direction: output } }
      root: AlwaysSuccess
    Main:
      root:
        Sequence:
          - NodeWithIntPorts: { input: "42", output: "{matching}" }
          - NodeWithGenericPorts: { input: "{matching}", output: "{generic_out}" }
          - NodeWithIntPorts: { input: "{matching}", output: "{result}" }
expect:
  status: success
  blackboard: { result: 168 }

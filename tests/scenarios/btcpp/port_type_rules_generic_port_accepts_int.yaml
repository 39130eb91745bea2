# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, GenericPort_AcceptsInt).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "An untyped input may read an int entry."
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
          - NodeWithIntPorts: { input: "42", output: "{value}" }
          - NodeWithGenericPorts: { input: "{value}" }
expect:
  status: success
  blackboard: { value: 84 }

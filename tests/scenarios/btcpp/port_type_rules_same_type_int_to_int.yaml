# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, SameType_IntToInt).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "An int output feeds an int input through an entry: 21 doubled twice."
inline:
  main: Main
  trees:
    NodeWithIntPorts:
      ports: { input: { type: int }, output: { type: int, direction: output } }
      root: { Script: { code: "output := input * 2" } }
    Main:
      root:
        Sequence:
          - NodeWithIntPorts: { input: "21", output: "{value}" }
          - NodeWithIntPorts: { input: "{value}", output: "{result}" }
expect:
  status: success
  blackboard: { value: 42, result: 84 }

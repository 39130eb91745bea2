# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringLiteralValidation_ValidFormat).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "The literal '42' on an int port loads as 42."
inline:
  main: Main
  trees:
    NodeWithIntPorts:
      ports: { input: { type: int }, output: { type: int, direction: output } }
      root: { Script: { code: "output := input * 2" } }
    Main:
      root:
        NodeWithIntPorts: { input: "42", output: "{result}" }
expect:
  status: success
  blackboard: { result: 84 }

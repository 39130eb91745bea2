# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, SameType_StringToString).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "A string output feeds a string input through an entry."
inline:
  main: Main
  trees:
    NodeWithStringPorts:
      ports: { input: { type: string }, output: { type: string, direction: output } }
      root: { Script: { code: "output := input" } }
    Main:
      root:
        Sequence:
          - NodeWithStringPorts: { input: hello, output: "{value}" }
          - NodeWithStringPorts: { input: "{value}", output: "{result}" }
expect:
  status: success
  blackboard: { result: hello }

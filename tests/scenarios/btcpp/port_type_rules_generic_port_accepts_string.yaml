# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, GenericPort_AcceptsString).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "An untyped input may read a string entry."
inline:
  main: Main
  trees:
    NodeWithStringPorts:
      ports: { input: { type: string }, output: { type: string, direction: output } }
      root: { Script: { code: "output := input" } }
    NodeWithGenericPorts:
      ports: { input: { type: any }, output: { type: any, direction: output } }
      root: AlwaysSuccess
    Main:
      root:
        Sequence:
          - NodeWithStringPorts: { input: hello, output: "{value}" }
          - NodeWithGenericPorts: { input: "{value}" }
expect:
  status: success
  blackboard: { value: hello }

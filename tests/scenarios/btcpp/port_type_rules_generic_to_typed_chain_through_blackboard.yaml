# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, GenericToTyped_ChainThroughBlackboard).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
description: "An int entry read by an untyped input is still an int for the next typed reader."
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
          - NodeWithIntPorts: { input: "10", output: "{value}" }
          - NodeWithGenericPorts: { input: "{value}", output: "{generic}" }
          - NodeWithIntPorts: { input: "{value}", output: "{result}" }
expect:
  status: success
  blackboard: { result: 40 }

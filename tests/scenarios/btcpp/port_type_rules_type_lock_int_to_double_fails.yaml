# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, TypeLock_IntToDouble_Fails).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# A deliberate difference (README, Tree files): BehaviorTree.CPP refuses an int output
# feeding a double input at load; jamb lets an int feed a float.
description: "An int output may feed a float input: the tree loads and the float reads 42."
inline:
  main: Main
  trees:
    NodeWithIntPorts:
      ports: { input: { type: int }, output: { type: int, direction: output } }
      root: { Script: { code: "output := input * 2" } }
    NodeWithDoublePorts:
      ports: { input: { type: float }, output: { type: float, direction: output } }
      root: { Script: { code: "output := input" } }
    Main:
      root:
        Sequence:
          - NodeWithIntPorts: { input: "21", output: "{value}" }
          - NodeWithDoublePorts: { input: "{value}", output: "{result}" }
expect:
  status: success
  blackboard: { result: 42 }

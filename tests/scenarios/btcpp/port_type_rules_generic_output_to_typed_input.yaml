# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, GenericOutput_ToTypedInput).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# The generic node writes nothing, so the typed reader finds the entry empty and
# fails (BehaviorTree.CPP's getInput fails the same way); the point is that the tree loads.
description: "An untyped output may be bound to the entry a typed input reads; types are checked when values flow."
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
          - NodeWithGenericPorts: { output: "{value}" }
          - NodeWithIntPorts: { input: "{value}", output: "{result}" }
expect:
  status: failure
  blackboard: { result: null }

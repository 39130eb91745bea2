# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, SameType_CustomTypeToCustomType).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# A named type's value is a mapping in jamb; BehaviorTree.CPP's text "1.5;2.5" is the
# test's own convertFromString, which jamb has no equivalent for.
description: "A value of a named type passes from an output to an input of that type."
inline:
  main: Main
  trees:
    NodeWithTestPointPorts:
      ports: { input: { type: TestPoint }, output: { type: TestPoint, direction: output } }
      root: { SetBlackboard: { output_key: "{output}", value: "{input}" } }
    Main:
      root:
        Sequence:
          - NodeWithTestPointPorts: { input: { x: 1.5, y: 2.5 }, output: "{point}" }
          - NodeWithTestPointPorts: { input: "{point}", output: "{result}" }
expect:
  status: success
  blackboard: { result: { x: 1.5, y: 2.5 } }

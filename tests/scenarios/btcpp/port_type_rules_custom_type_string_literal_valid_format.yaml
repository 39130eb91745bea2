# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, CustomTypeStringLiteral_ValidFormat).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# A named type's literal is a mapping in jamb (see SameType_CustomTypeToCustomType).
description: "A literal point on a port of a named type loads and is passed on."
inline:
  main: Main
  trees:
    NodeWithTestPointPorts:
      ports: { input: { type: TestPoint }, output: { type: TestPoint, direction: output } }
      root: { SetBlackboard: { output_key: "{output}", value: "{input}" } }
    Main:
      root:
        NodeWithTestPointPorts: { input: { x: 1.5, y: 2.5 }, output: "{result}" }
expect:
  status: success
  blackboard: { result: { x: 1.5, y: 2.5 } }

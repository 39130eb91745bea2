# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToCustomType_ViaConvertFromString).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# jamb has no text form for a named type (the test's "1.0;2.0" is its own
# convertFromString): SetBlackboard writes the point as a mapping.
description: "SetBlackboard writes a point; an input of the named type reads it."
inline:
  main: Main
  trees:
    NodeWithTestPointPorts:
      ports: { input: { type: TestPoint }, output: { type: TestPoint, direction: output } }
      root: { SetBlackboard: { output_key: "{output}", value: "{input}" } }
    Main:
      root:
        Sequence:
          - SetBlackboard: { value: { x: 1.0, y: 2.0 }, output_key: point }
          - NodeWithTestPointPorts: { input: "{point}", output: "{result}" }
expect:
  status: success
  blackboard: { result: { x: 1.0, y: 2.0 } }

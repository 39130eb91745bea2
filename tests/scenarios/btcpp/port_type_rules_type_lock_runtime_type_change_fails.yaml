# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, TypeLock_RuntimeTypeChange_Fails).
# The test's C++ TestPoint is a mapping here; jamb fails the writing node (reason PortType)
# where BehaviorTree.CPP throws from the tick.
description: An entry whose first value was a point keeps that type; SetBlackboard cannot make it the text "Hello!".
inline:
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { value: "{point_value}", output_key: other_point }
          - Sleep: { msec: 5 }
          - SetBlackboard: { name: overwrite, value: "{string_value}", output_key: other_point }
          - Reached
blackboard: { point_value: { x: 2, y: 7 }, string_value: "Hello!" }
mocks: { Reached: [success] }
expect:
  status: failure
  calls: { Reached: 0 }
  blackboard: { other_point: { x: 2, y: 7 } }

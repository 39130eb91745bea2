# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToDouble_ViaConvertFromString).
# jamb's reader of a converted real is a built-in one (LoopDouble's queue, which
# writes what it read to its float output).
description: "SetBlackboard writes the text '3.14'; a float reader reads it as 3.14."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { value: "3.14", output_key: value }
          - LoopDouble: { queue: "{value}", value: "{result}", child: AlwaysSuccess }
expect:
  status: success
  blackboard: { result: 3.14 }

# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToInt_ViaConvertFromString).
# jamb's reader of a converted int is a built-in int port (Repeat's num_cycles): a
# tree's own ports pass values to scripts as they are.
description: "SetBlackboard writes the text '3'; an int port reads it as 3."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { value: "3", output_key: value }
          - Repeat: { num_cycles: "{value}", child: Counted }
mocks: { Counted: [success] }
expect:
  status: success
  calls: { Counted: 3 }

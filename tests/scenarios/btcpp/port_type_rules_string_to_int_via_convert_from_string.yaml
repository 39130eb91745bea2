# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToInt_ViaConvertFromString).
# jamb's reader of a converted int is a built-in int port (Repeat's num_cycles): a
# tree's own ports pass values to scripts as they are. The int port fixes the entry's
# type when the tree is built, so the text is read as an int when it is written.
description: "The text '3' written to an entry an int port reads is the int 3."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          # A script's string literal is text.
          - Script: { code: "value := '3'" }
          - Repeat: { num_cycles: "{value}", child: Counted }
mocks: { Counted: [success] }
expect:
  status: success
  calls: { Counted: 3 }
  blackboard: { value: 3 }

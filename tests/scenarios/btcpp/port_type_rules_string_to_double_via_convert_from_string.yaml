# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToDouble_ViaConvertFromString).
# jamb's reader of a converted real is a built-in one (LoopDouble's queue, which
# writes what it read to its float output).
description: "An entry holding the text '3.14' is read as 3.14 by a reader of reals."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          # A script's string literal: the entry surely holds text.
          - Script: { code: "value := '3.14'" }
          - LoopDouble: { queue: "{value}", value: "{result}", child: AlwaysSuccess }
expect:
  status: success
  blackboard: { value: "3.14", result: 3.14 }

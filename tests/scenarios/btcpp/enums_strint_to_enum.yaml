# Ported from BehaviorTree.CPP tests/gtest_enums.cpp, TEST(Enums, StrintToEnum).
# The test reads each value through a C++ enum port; here SetBlackboard carries the port
# values and conditions compare them with the enum names. jamb's enums are names, not
# numbers (a deliberate difference), so the test's `color="2"` for Green has no equivalent.
description: "A script assigns an enum by name, and a port written with an enum's name holds that enum."
enums: [Red, Blue, Green, Undefined]
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: " my_color := Red " }
          - SetBlackboard: { output_key: maybe_blue, value: Blue }
          - SetBlackboard: { output_key: maybe_red, value: "{my_color}" }
          - ScriptCondition: { code: "maybe_blue == Blue && maybe_blue != Red" }
          - ScriptCondition: { code: "maybe_red == Red && my_color != Green" }
expect:
  status: success
  blackboard: { my_color: Red, maybe_blue: Blue, maybe_red: Red }

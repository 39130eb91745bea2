# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, NotInitializedComparison):
# an entry that exists without a value (BehaviorTree.CPP: created from a port, empty; jamb: an
# entry holding null) fails comparisons, arithmetic and updates.
description: Comparing or computing with an entry that holds no value fails with ScriptError.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Inverter: { ScriptCondition: { code: "x < 0" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
          - Inverter: { ScriptCondition: { code: "x == 0" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
          - Inverter: { ScriptCondition: { code: "x > 0" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
          - Inverter: { Script: { code: "r := x + 1" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
          - Inverter: { Script: { code: "x += 1" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
blackboard: { x: ~ }
expect:
  status: success
  blackboard: { x: ~, r: ~ }

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, ChainedComparisons):
# `a < b < c` is `a < b && b < c`.
description: Comparisons chain.
inline:
  trees:
    Main:
      root:
        Sequence:
          - ScriptCondition: { code: "1 < 2 < 3" }
          - ScriptCondition: { code: "3 > 2 > 1" }
          - Inverter: { ScriptCondition: { code: "1 < 2 > 3" } }
          - ScriptCondition: { code: "5 == 5 == 5" }
          - ScriptCondition: { code: "5 == 5 != 3" }
          - ScriptCondition: { code: "1 <= 2 <= 3" }
          - ScriptCondition: { code: "3 >= 2 >= 1" }
expect:
  status: success

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, OperatorPrecedence):
# & binds tighter than |, | tighter than &&, && tighter than ||; parentheses override.
description: Operator precedence as BehaviorTree.CPP has it.
inline:
  trees:
    Main:
      root:
        Script: { code: "a := 6 | 3 & 5; b := true && (6 | 0); c := false || true && true; d := false && true || true; e := (2 + 3) * 4; f := 2 * (3 + 4)" }
expect:
  status: success
  blackboard: { a: 7, b: true, c: true, d: true, e: 20, f: 14 }

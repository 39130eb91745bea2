# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, TernaryExpressions):
# cond ? a : b with literals, expressions and comparisons.
description: The ternary operator.
inline:
  trees:
    Main:
      root:
        Script: { code: "a := true ? 1 : 2; b := false ? 1 : 2; c := true ? 2 + 3 : 10; d := false ? 10 : 2 + 3; e := 3 > 2 ? 'yes' : 'no'; f := 3 < 2 ? 'yes' : 'no'" }
expect:
  status: success
  blackboard: { a: 1, b: 2, c: 5, d: 5, e: "yes", f: "no" }

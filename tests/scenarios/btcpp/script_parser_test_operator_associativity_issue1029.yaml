# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, OperatorAssociativity_Issue1029):
# + - * / and .. are left-associative.
description: Arithmetic and concatenation associate to the left.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "a := 5 - 2 + 1; b := 10 - 3 - 2; c := 2 + 3 - 1; d := 12 / 3 / 2; e := 12 / 3 * 2; f := 2 + 3 * 4 - 1" }
          - Script: { code: "A:='hello'; B:=' world'; g := A .. B" }
          - Script: { code: "h := A .. ' ' .. B" }
expect:
  status: success
  blackboard: { a: 4, b: 5, c: 4, d: 2, e: 8, f: 13, g: hello world, h: hello  world }

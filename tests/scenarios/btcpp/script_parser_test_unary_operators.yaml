# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, UnaryOperators):
# !, ~ and unary minus.
description: Logical not, bitwise complement and negation.
inline:
  trees:
    Main:
      root:
        Script: { code: "a := !true; b := !false; c := !!true; d := ~0; e := -(3 + 2); f := 10 + -3" }
expect:
  status: success
  blackboard: { a: false, b: true, c: true, d: -1, e: -5, f: 7 }

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, AnyTypes):
# integer, hex, real and signed-exponent literals, strings, and true/false as 1 and 0.
description: Script literals have BehaviorTree.CPP's values (hex, exponents, booleans as 1 and 0).
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "a := 628; b := -628; c := 0x100; d := 0X100" }
          - Script: { code: "e := 3.14; f := -3.14; g := 3.14e2; h := 3.14e-2; i := 3e2; j := 3e-2" }
          - Script: { code: "s := 'hello world '" }
          - ScriptCondition: { code: "true == 1 && false == 0 && true + 0 == 1" }
expect:
  status: success
  blackboard:
    { a: 628, b: -628, c: 256, d: 256, e: 3.14, f: -3.14, g: 314, h: 0.0314, i: 300, j: 0.03, s: "hello world " }

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, MultipleStatements):
# empty statements between semicolons, and the last statement's value.
description: Repeated semicolons are empty statements; the last statement gives the value.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "a:=1;;; b:=2;;" }
          - ScriptCondition: { code: "a == 1 && b == 2" }
          - ScriptCondition: { code: "a:=10; b:=20; a+b == 30" }
expect:
  status: success
  blackboard: { a: 10, b: 20 }

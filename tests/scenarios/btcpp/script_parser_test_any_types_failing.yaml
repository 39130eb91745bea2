# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, AnyTypes_Failing):
# an undefined name fails when the script runs. The malformed numbers of that test (`0X100g`,
# `3foo`, `65.`, ...) are load errors in jamb; src/bt/script/btcpp_tests.rs checks them.
description: A script naming an entry that is not set fails with ScriptError.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Inverter: { Script: { code: "foo" } }
          - ScriptCondition: { code: "last_failure == ScriptError" }
expect:
  status: success

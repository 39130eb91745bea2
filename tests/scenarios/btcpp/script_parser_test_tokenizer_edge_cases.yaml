# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, TokenizerEdgeCases):
# `A..B` is A .. B. The rest of that test (unterminated strings, `0x`, `3e+`, empty scripts)
# are load errors in jamb; src/bt/script/btcpp_tests.rs checks them.
description: Two dots between names concatenate them.
inline:
  trees:
    Main:
      root:
        Script: { code: "A:='65'; B:='66'; C := A..B" }
expect:
  status: success
  blackboard: { C: "6566" }

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, NewLine):
# a newline after a statement's `;`.
description: Statements may be split over lines.
inline:
  trees:
    Main:
      root:
        Script: { code: "A:=5;\nB:=6" }
expect:
  status: success
  blackboard: { A: 5, B: 6 }

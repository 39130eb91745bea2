# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, Issue595):
# a node writes 0 to find_enemy; `_skipIf="find_enemy==0"` then skips the next node.
description: A precondition compares an entry a node wrote with a number literal.
inline:
  trees:
    Main:
      root:
        Sequence:
          - SampleNode595: { find_enemy: "{find_enemy}" }
          - TestA: { _skipIf: "find_enemy==0" }
mocks:
  SampleNode595: [{ success: { outputs: { find_enemy: 0 } } }]
  TestA: [success]
expect:
  status: success
  calls: { SampleNode595: 1, TestA: 0 }

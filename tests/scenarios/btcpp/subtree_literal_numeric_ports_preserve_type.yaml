# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, LiteralNumericPortsPreserveType).
# The subtree's ports are untyped (BehaviorTree.CPP's SubTree has no model here):
# a literal that reads as a number is a number, one that does not stays text
# (YAML's reading of a plain scalar; a quoted "42" would be text).
description: "Literal numbers passed to untyped subtree ports stay numbers, so scripts do arithmetic on them; a remapped int entry too."
inline:
  main: MainTree
  trees:
    DoMath:
      ports: { int_val: { type: any }, dbl_val: { type: any }, str_val: { type: any }, remapped_val: { type: any } }
      root:
        Sequence:
          - ScriptCondition: { code: " int_val + 1 == 43 " }
          - ScriptCondition: { code: " dbl_val > 3.0 " }
          - ScriptCondition: { code: " remapped_val + 1 == 101 " }
          - ScriptCondition: { code: " str_val == 'hello' " }
    MainTree:
      root:
        Sequence:
          - SubTree: { id: DoMath, int_val: 42, dbl_val: 3.14, str_val: hello, remapped_val: "{from_parent}" }
blackboard: { from_parent: 100 }
expect:
  status: success

# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(ParserTest, Issue605_whitespaces).
description: A remap written with trailing spaces still names the parent's entry, which the subtree's script writes.
inline:
  main: MainTree
  trees:
    MySubtree:
      ports: { sub_value: { type: any } }
      root:
        Script: { code: " sub_value:=false " }
    MainTree:
      root:
        Sequence:
          - Script: { code: " my_value:=true " }
          - MySubtree: { sub_value: "{my_value}  " }
expect:
  status: success
  blackboard: { my_value: false }

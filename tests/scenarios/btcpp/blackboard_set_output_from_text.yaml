# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, SetOutputFromText).
description: An entry an output port names exists from the build, so a script may assign it with '='.
inline:
  main: Main
  trees:
    # BehaviorTree.CPP's BB_TestNode (int in_port, int out_port = 2 * in_port) as a tree.
    BB_TestNode:
      ports:
        in_port: { type: int }
        out_port: { type: int, direction: output }
      root:
        Script: { code: "out_port := in_port * 2" }
    Main:
      root:
        Sequence:
          - BB_TestNode: { in_port: 11, out_port: "{my_port}" }
          - Script: { code: "my_port=-43" }
expect:
  status: success
  blackboard: { my_port: -43 }

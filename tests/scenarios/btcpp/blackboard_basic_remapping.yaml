# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, BasicRemapping).
description: Ports remapped to other entries read and write those.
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
        BB_TestNode: { in_port: "{my_input_port}", out_port: "{my_output_port}" }
blackboard: { my_input_port: 11 }
expect:
  status: success
  blackboard: { my_output_port: 22 }

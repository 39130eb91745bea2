# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, GetInputsFromText).
# The test's first half (a node built without a blackboard) is C++ API only.
description: A literal input is read as the port's type; the output goes to the entry named like the port.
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
        BB_TestNode: { in_port: 11, out_port: "{=}" }
expect:
  status: success
  blackboard: { out_port: 22 }

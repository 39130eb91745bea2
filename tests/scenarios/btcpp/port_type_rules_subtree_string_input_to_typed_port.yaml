# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, SubtreeStringInput_ToTypedPort).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# The typed reader is LoopDouble's queue (see StringToVector_ViaConvertFromString).
description: "The text '3;7' passed to a subtree reaches a reader of reals as 3 and 7."
inline:
  main: Main
  trees:
    Sub:
      ports: { values: { type: any } }
      root:
        LoopDouble:
          queue: "{values}"
          value: "{x}"
          child: { Script: { code: "@sum := @sum * 10 + x" } }
    Main:
      root:
        SubTree: { id: Sub, values: "3;7" }
blackboard: { sum: 0 }
expect:
  status: success
  blackboard: { sum: 37 }

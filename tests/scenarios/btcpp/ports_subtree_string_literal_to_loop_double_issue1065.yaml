# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, SubtreeStringLiteralToLoopDouble_Issue1065).
# CollectDouble is a mock folding the values into `sum`, which the subtree remaps to the root.
description: A subtree's text literal "1;2;3" reaches LoopDouble through a port and is read as a queue of reals.
inline:
  main: MainTree
  trees:
    LoopSubTree:
      ports: { queue: { type: any } }
      root:
        LoopDouble:
          queue: "{queue}"
          value: "{number}"
          child: { CollectDouble: { value: "{number}" } }
    MainTree:
      root:
        SubTree: { id: LoopSubTree, queue: "1;2;3" }
blackboard: { sum: 0.0 }
mocks:
  CollectDouble: [{ script: "@sum := @sum * 10 + number" }]
expect:
  status: success
  calls: { CollectDouble: 3 }
  blackboard: { sum: 123 }

# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, EmptyQueue_ReturnsSuccess).
description: "An empty queue returns if_empty (SUCCESS) without ticking the child."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "", if_empty: SUCCESS, value: "{val}", child: CountTicks }
mocks:
  CountTicks: [success]
expect:
  status: success
  ticks: 1
  calls: { CountTicks: 0 }

# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, EmptyQueue_ReturnsSkipped).
description: "An empty queue returns if_empty (SKIPPED) without ticking the child."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "", if_empty: SKIPPED, value: "{val}", child: CountTicks }
mocks:
  CountTicks: [success]
expect:
  status: skipped
  ticks: 1
  calls: { CountTicks: 0 }

# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, EmptyQueue_ReturnsFailure).
description: "An empty queue returns if_empty (FAILURE) without ticking the child."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "", if_empty: FAILURE, value: "{val}", child: CountTicks }
mocks:
  CountTicks: [success]
expect:
  status: failure
  ticks: 1
  calls: { CountTicks: 0 }

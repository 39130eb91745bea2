# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, RestartAfterCompletion).
# The test halts the tree and runs it again; here Repeat runs the loop twice,
# resetting it in between as the halt does.
description: "A loop that finished starts over from the whole queue when run again."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            LoopInt: { queue: "1;2;3", value: "{val}", child: CountTicks }
mocks:
  CountTicks: [success]
expect:
  status: success
  calls: { CountTicks: 6 }

# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, RestartAfterCompletion_VectorFromBlackboard).
# The test halts the tree and runs it again; here Repeat runs the loop twice.
description: "A loop over an entry reads the entry again when it starts over."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            LoopInt: { queue: "{my_vector}", value: "{val}", child: CountTicks }
blackboard: { my_vector: [1, 2, 3] }
mocks:
  CountTicks: [success]
expect:
  status: success
  calls: { CountTicks: 6 }
  blackboard: { my_vector: [1, 2, 3] }

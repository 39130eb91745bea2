# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, DynamicQueueFromBlackboard).
# jamb's entries have no shared queue: a list stands for both BehaviorTree.CPP's
# SharedQueue and std::vector (VectorInput_Issue969), and it is copied, not consumed.
description: "A queue in a blackboard entry (a list) is looped over in order."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "{my_queue}", value: "{val}", child: RecordIntValue }
blackboard: { n: 0, my_queue: [10, 20, 30] }
mocks:
  RecordIntValue: [{script: "n := n + 1; val == n * 10"}]
expect:
  status: success
  calls: { RecordIntValue: 3 }
  blackboard: { n: 3, my_queue: [10, 20, 30] }

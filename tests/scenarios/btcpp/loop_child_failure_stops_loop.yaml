# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, ChildFailure_StopsLoop).
description: "The child's failure on the third element fails the loop; the rest are not popped."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "1;2;3;4;5", value: "{val}", child: FailOnThird }
mocks:
  FailOnThird: [success, success, failure]
expect:
  status: failure
  calls: { FailOnThird: 3 }
  blackboard: { val: 3 }

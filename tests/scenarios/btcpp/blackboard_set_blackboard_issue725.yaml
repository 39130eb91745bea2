# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, SetBlackboard_Issue725).
# The test's C++ Point is a mapping here.
description: SetBlackboard copies a structured entry into a new one.
inline:
  trees:
    MainTree:
      root:
        SetBlackboard: { value: "{first_point}", output_key: other_point }
blackboard: { first_point: { x: 2, y: 7 } }
expect:
  status: success
  blackboard: { other_point: { x: 2, y: 7 } }

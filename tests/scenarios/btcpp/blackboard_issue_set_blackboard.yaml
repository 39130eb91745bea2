# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, IssueSetBlackboard).
# The test's ComparisonNode is a ScriptCondition here; the remap keeps the test's trailing spaces.
description: An entry set by SetBlackboard reaches a subtree through a remap written with trailing spaces.
inline:
  main: MainTree
  trees:
    MySubtree:
      ports: { value: { type: any } }
      root:
        ScriptCondition: { code: "value == 42" }
    MainTree:
      root:
        Sequence:
          - SetBlackboard: { value: 42, output_key: value }
          - MySubtree: { value: "{value}  " }
expect:
  status: success
  blackboard: { value: 42 }

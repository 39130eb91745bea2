# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, TestNodePostScriptReadsStatusNamedBlackboardKey).
description: "In a post script, an entry named like a status is read as the entry."
inline:
  trees:
    Main:
      root:
        AlwaysSuccess: { name: action_A }
blackboard: { SUCCESS: 99 }
mocks:
  action_A: [{status_script: "'SUCCESS'", post_script: "observed := SUCCESS"}]
expect:
  status: success
  blackboard: { observed: 99 }

# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, JsonStringSubstitution_Issue930).
description: "A built-in leaf replaced by instance name runs the replacement; the tree finishes."
inline:
  trees:
    Main:
      root:
        Sequence:
          - AlwaysSuccess: { name: action_A }
          - AlwaysSuccess: { name: action_B }
mocks:
  # Running one tick first, so that only the replacement can take two steps.
  action_B: [{running: 1, then: success}]
expect:
  status: success
  steps: 2
  calls: { action_A: 1, action_B: 1 }

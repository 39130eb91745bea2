# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, TestNodeConfigAsyncSubstitution_Issue930).
description: "A mock that runs 100 ms before succeeding lets the tree finish instead of hanging."
inline:
  trees:
    Main:
      root:
        Sequence:
          - AlwaysSuccess: { name: action_A }
          - AlwaysSuccess: { name: action_B }
mocks:
  # async_delay 100 ms: running for 10 ticks of 10 ms.
  action_B: [{running: 10, then: success}]
expect:
  status: success
  steps: 11
  ticked: { action_B: 11 }

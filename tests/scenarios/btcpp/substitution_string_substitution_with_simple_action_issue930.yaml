# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, StringSubstitutionWithSimpleAction_Issue930).
description: "A replaced action after a Delay runs once the delay is over; the tree finishes instead of hanging."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Delay: { delay_msec: 100, child: AlwaysSuccess }
          - SaySomething: { name: action_to_replace, message: hello }
mocks:
  # The registered action fails here, so only its replacement (by instance name) succeeds.
  SaySomething: [failure]
  action_to_replace: [success]
expect:
  status: success
  calls: { action_to_replace: 1 }
  steps: 11

# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, JsonStringSubstitutionWithDelay_Issue930).
description: "A Script replaced by instance name after a Delay: the replacement runs instead of the script."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Delay: { delay_msec: 50, child: AlwaysSuccess }
          - Script: { name: script_2, code: " val:=1 " }
mocks:
  script_2: [success]
expect:
  status: success
  steps: 6
  calls: { script_2: 1 }
  blackboard: { val: null }

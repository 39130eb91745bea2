# Ported from BehaviorTree.CPP tests/gtest_postconditions.cpp, TEST(PostConditions, BasicTest).
description: "_onSuccess runs after a success, _onFailure after a failure, also when the failure comes from the node's own _failureIf."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1; B:=1; C:=1; D:=1" }
          - AlwaysSuccess: { _onSuccess: "B=42" }
          - ForceSuccess: { AlwaysSuccess: { _failureIf: "A!=0", _onFailure: "C=42" } }
          - ForceSuccess: { AlwaysFailure: { _onFailure: "D=42" } }
expect:
  status: success
  blackboard: { A: 1, B: 42, C: 42, D: 42 }

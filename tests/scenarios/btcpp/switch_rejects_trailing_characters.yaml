# Ported from BehaviorTree.CPP tests/gtest_switch.cpp, TEST(SwitchStringEquality, RejectsTrailingCharacters)
# (the pairs of CheckStringEquality, each as a Switch2 whose wrong branch fails).
description: "A case matches the same text or the same number; a text with trailing characters matches no number."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Switch2: { variable: "{v1}", case_1: "5", children: [AlwaysSuccess, AlwaysFailure, AlwaysFailure] }
          - Switch2: { variable: "{v2}", case_1: "5.0", children: [AlwaysSuccess, AlwaysFailure, AlwaysFailure] }
          - Switch2: { variable: "{v3}", case_1: "42", children: [AlwaysSuccess, AlwaysFailure, AlwaysFailure] }
          - Switch2: { variable: "{v4}", case_1: "-7", children: [AlwaysSuccess, AlwaysFailure, AlwaysFailure] }
          - Switch2: { variable: "{v5}", case_1: "5", children: [AlwaysFailure, AlwaysFailure, AlwaysSuccess] }
          - Switch2: { variable: "{v6}", case_1: "42", children: [AlwaysFailure, AlwaysFailure, AlwaysSuccess] }
          - Switch2: { variable: "{v7}", case_1: "1.0", children: [AlwaysFailure, AlwaysFailure, AlwaysSuccess] }
          - Switch2: { variable: "{v8}", case_1: "5", children: [AlwaysFailure, AlwaysFailure, AlwaysSuccess] }
          - Switch2: { variable: "{v9}", case_1: "1", children: [AlwaysFailure, AlwaysFailure, AlwaysSuccess] }
blackboard:
  v1: "5"
  v2: "5"
  v3: "42"
  v4: "-7"
  v5: "5abc"
  v6: "42xxxx"
  v7: "1.0junk"
  v8: "5 "
  v9: "none"
expect:
  status: success
  ticks: 1

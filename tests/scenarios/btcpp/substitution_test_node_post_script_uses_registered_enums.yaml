# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, TestNodePostScriptUsesRegisteredEnums).
# The test registers the enum EXPECTED_VALUE = 42; jamb's enums are names, so the entry holds the name.
enums: [EXPECTED_VALUE]
description: "A mock's post script sees the tree's enums."
inline:
  trees:
    Main:
      root:
        AlwaysSuccess: { name: action_A }
mocks:
  action_A: [{status_script: "SUCCESS", post_script: "observed := EXPECTED_VALUE"}]
expect:
  status: success
  blackboard: { observed: EXPECTED_VALUE }

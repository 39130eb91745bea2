# Ported from BehaviorTree.CPP tests/gtest_substitution.cpp, TEST(Substitution, StringSubstitutionRegistrationID_Issue930).
# The test's check of the registration ID is C++ API; what remains is that the replacement
# runs in the node's place. Its replacement succeeds, as AlwaysSuccess would; here it fails,
# so that only the replacement can give the status.
description: "A replaced node's place in the tree is taken by the replacement: the tree ends with its status."
inline:
  trees:
    Main:
      root:
        AlwaysSuccess: { name: target_node }
mocks:
  target_node: [failure]
expect:
  status: failure
  calls: { target_node: 1 }

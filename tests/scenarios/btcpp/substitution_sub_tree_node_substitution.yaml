# From BehaviorTree.CPP 4.10, tests/gtest_substitution.cpp, TEST(Substitution, SubTreeNodeSubstitution).
# A mock keyed by a subtree call's instance name replaces the whole call; the
# subtree is not built. The test's Child is AlwaysSuccess; here it fails, so only
# the replacement can succeed.
description: "A mock named like a subtree call replaces the call."
inline:
  main: Parent
  trees:
    Parent:
      root: { SubTree: { id: Child, name: child } }
    Child:
      root: AlwaysFailure
mocks: { child: [success] }
expect:
  status: success
  calls: { child: 1 }

# From BehaviorTree.CPP 4.10, tests/gtest_updates.cpp, TEST(EntryUpdates, Initialized).
description: An entry written before the subtree first looks counts as updated, for both watchers.
inline:
  main: Main
  trees:
    Check:
      root:
        Sequence:
          - Fallback:
              - WasEntryUpdated: { entry: A }
              - TestA
          - SkipUnlessUpdated: { entry: A, child: TestB }
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1;B:=1" }
          - SubTree: { id: Check, _autoremap: true }
mocks: { TestA: [success], TestB: [success] }
expect:
  status: success
  calls: { TestA: 0, TestB: 1 }

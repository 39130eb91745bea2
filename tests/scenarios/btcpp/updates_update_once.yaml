# From BehaviorTree.CPP 4.10, tests/gtest_updates.cpp, TEST(EntryUpdates, UpdateOnce).
description: Written once and checked twice, the entry is updated the first time only.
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
          - Script: { code: "A:=1" }
          - Repeat:
              num_cycles: 2
              child: { SubTree: { id: Check, _autoremap: true } }
mocks: { TestA: [success], TestB: [success] }
expect:
  status: success
  calls: { TestA: 1, TestB: 1 }

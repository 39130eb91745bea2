# From BehaviorTree.CPP 4.10, tests/gtest_updates.cpp, TEST(EntryUpdates, NoEntry).
description: An entry nobody wrote or named is not updated; the fallback runs TestA and TestB is skipped.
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
          - SubTree: { id: Check, _autoremap: true }
mocks: { TestA: [success], TestB: [success] }
expect:
  status: success
  calls: { TestA: 1, TestB: 0 }

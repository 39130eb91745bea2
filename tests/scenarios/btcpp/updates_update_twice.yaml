# From BehaviorTree.CPP 4.10, tests/gtest_updates.cpp, TEST(EntryUpdates, UpdateTwice).
description: Writing the same value again is an update; each of the two checks sees one.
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
        Repeat:
          num_cycles: 2
          child:
            Sequence:
              - Script: { code: "A:=1" }
              - SubTree: { id: Check, _autoremap: true }
mocks: { TestA: [success], TestB: [success] }
expect:
  status: success
  calls: { TestA: 0, TestB: 2 }

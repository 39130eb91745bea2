# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreeIssue592).
description: A subtree sees its entry through an explicit remap, and through _autoremap.
inline:
  main: Outer_Tree
  trees:
    Inner_Tree:
      ports: { variable: { type: string } }
      root:
        Sequence:
          - TestA: { _skipIf: "variable != 'test'" }
    Outer_Tree:
      root:
        Sequence:
          - Script: { code: "variable := 'test'" }
          - Script: { code: "var := 'test'" }
          - SubTree: { id: Inner_Tree, _autoremap: false, variable: "{var}" }
          - SubTree: { id: Inner_Tree, _autoremap: true }
mocks: { TestA: [success] }
expect:
  status: success
  calls: { TestA: 2 }

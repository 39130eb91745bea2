# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreePlusA).
# SaySomething is a mock checking each message in turn. The scripts assign with '=' entries
# that exist, empty, because the subtrees' ports name them.
description: A subtree port remapped to an entry, set to a literal, and auto-remapped; '=' assigns entries the build created.
inline:
  main: MainTree
  trees:
    mySubtree:
      ports: { param: { type: string } }
      root:
        SaySomething: { message: "{param}" }
    MainTree:
      root:
        Sequence:
          - Script: { code: "myParam = 'Hello' " }
          - SubTree: { id: mySubtree, param: "{myParam}" }
          - SubTree: { id: mySubtree, param: World }
          - Script: { code: "param = 'Auto remapped' " }
          - SubTree: { id: mySubtree, _autoremap: true }
mocks:
  SaySomething:
    - { script: "param == 'Hello'" }
    - { script: "param == 'World'" }
    - { script: "param == 'Auto remapped'" }
expect:
  status: success
  calls: { SaySomething: 3 }

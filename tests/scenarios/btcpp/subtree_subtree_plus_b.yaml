# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreePlusB).
# SaySomething is a mock checking each message in turn; jamb declares the ports the node binds.
description: One auto-remapped subtree with a remapped port, a literal port and an entry reached by auto-remapping.
inline:
  main: MainTree
  trees:
    mySubtree:
      ports: { param1: { type: string }, param2: { type: string } }
      root:
        Sequence:
          - SaySomething: { message: "{param1}" }
          - SaySomething: { message: "{param2}" }
          - SaySomething: { message: "{param3}" }
    MainTree:
      root:
        Sequence:
          - Script: { code: "myParam = 'Hello World'; param3='Auto remapped' " }
          - SubTree: { id: mySubtree, _autoremap: true, param1: "{myParam}", param2: Straight Talking }
mocks:
  SaySomething:
    - { script: "param1 == 'Hello World'" }
    - { script: "param2 == 'Straight Talking'" }
    - { script: "param3 == 'Auto remapped'" }
expect:
  status: success
  calls: { SaySomething: 3 }

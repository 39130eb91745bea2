# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, RemappingIssue696).
# PrintToConsole is a mock; each start checks the message the test's console received.
description: "An auto-remapped subtree sees a literal port of its parent subtree (msg2) and its own literal (msg1)."
inline:
  main: MainTree
  trees:
    Subtree1:
      ports: { msg1: { type: string }, msg2: { type: string } }
      root:
        Sequence:
          - PrintToConsole: { message: "{msg1}" }
          - PrintToConsole: { message: "{msg2}" }
    Subtree2:
      ports: { msg2: { type: string } }
      root:
        Sequence:
          - SubTree: { id: Subtree1, msg1: foo1, _autoremap: true }
          - SubTree: { id: Subtree1, msg1: foo2, _autoremap: true }
    MainTree:
      root:
        SubTree: { id: Subtree2, msg2: bar }
mocks:
  PrintToConsole:
    - { script: "msg1 == 'foo1'" }
    - { script: "msg2 == 'bar'" }
    - { script: "msg1 == 'foo2'" }
    - { script: "msg2 == 'bar'" }
expect:
  status: success
  calls: { PrintToConsole: 4 }

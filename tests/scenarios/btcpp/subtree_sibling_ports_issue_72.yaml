# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SiblingPorts_Issue_72).
# SaySomething is a mock checking each message in turn; the test's count of subtree
# instances is C++ API.
description: Two instances of one subtree remap the same parent entry and each sees its value at the time.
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
          - Script: { code: " myParam = 'hello' " }
          - SubTree: { id: mySubtree, param: "{myParam}" }
          - Script: { code: " myParam = 'world' " }
          - SubTree: { id: mySubtree, param: "{myParam}" }
mocks:
  SaySomething: [{ script: "param == 'hello'" }, { script: "param == 'world'" }]
expect:
  status: success
  calls: { SaySomething: 2 }

# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, RootBlackboard).
description: "@key names the root blackboard's entry from any subtree depth, in scripts and in port remaps."
inline:
  main: MainTree
  trees:
    # BehaviorTree.CPP's BB_TestNode (int in_port, int out_port = 2 * in_port) as a tree.
    BB_TestNode:
      ports:
        in_port: { type: int }
        out_port: { type: int, direction: output }
      root:
        Script: { code: "out_port := in_port * 2" }
    SubA:
      root:
        Sequence:
          - SubB
          - Script: { code: " @var3:=3 " }
    SubB:
      root:
        Sequence:
          - SaySomething: { message: "{@msg}" }
          - Script: { code: " @var4:=4 " }
    Sub_Issue823:
      root:
        BB_TestNode: { in_port: 2, out_port: "{@var5}" }
    MainTree:
      root:
        Sequence:
          - Script: { code: " msg:='hello' " }
          - SubA
          - Script: { code: "@var5:=0" }
          - Sub_Issue823
          - Script: { code: " var1:=1 " }
          - Script: { code: " @var2:=2 " }
mocks:
  SaySomething: [{ script: "@msg == 'hello'" }]
expect:
  status: success
  calls: { SaySomething: 1 }
  blackboard: { var1: 1, var2: 2, var3: 3, var4: 4, var5: 4 }

# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreeNav2_Issue563).
# NaughtyNav2Node reads `ros_node` from its own scope without a port; the mock
# reads it the same way, through three auto-remapped subtree levels. SaySomething
# is a mock that checks the entry its message names.
description: "A leaf three _autoremap levels down reads a root entry no port names, and an entry a script wrote there is seen by the caller."
inline:
  main: Tree1
  trees:
    Tree1:
      root:
        Sequence:
          - SetBlackboard: { output_key: the_message, value: hello world }
          - SubTree: { id: Tree2, _autoremap: true }
          - SaySomething: { message: "{reply}" }
    Tree2:
      root: { SubTree: { id: Tree3, _autoremap: true } }
    Tree3:
      root: { SubTree: { id: Talker, _autoremap: true } }
    Talker:
      root:
        Sequence:
          - SaySomething: { message: "{the_message}" }
          - Script: { code: " reply:='done' " }
          - NaughtyNav2Node
blackboard: { ros_node: nav2_shouldnt_do_this }
mocks:
  # One outcome per start, each reading the entry its message names: Talker's first, then the reply.
  SaySomething: [{ script: "the_message == 'hello world'" }, { script: "reply == 'done'" }]
  NaughtyNav2Node: [{ script: "ros_node == 'nav2_shouldnt_do_this'" }]
expect:
  status: success
  steps: 1
  calls: { SaySomething: 2, NaughtyNav2Node: 1 }
  blackboard: { reply: done }

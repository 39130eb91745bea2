# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreeNav2_Issue563).
# NaughtyNav2Node reads `ros_node` from its own scope without a port; the mock
# reads it the same way, through three auto-remapped subtree levels. SaySomething
# is a mock that checks the message it was given.
description: "A leaf three _autoremap levels down reads a root entry no port names, and an entry a script wrote there is seen by the caller."
inline:
  main: Tree1
  trees:
    Tree1:
      root:
        Sequence:
          - SetBlackboard: { output_key: the_message, value: hello world }
          - SubTree: { id: Tree2, _autoremap: true }
          - SaySomething: { name: say_reply, message: "{reply}" }
    Tree2:
      root: { SubTree: { id: Tree3, _autoremap: true } }
    Tree3:
      root: { SubTree: { id: Talker, _autoremap: true } }
    Talker:
      root:
        Sequence:
          - SaySomething: { name: say_message, message: "{the_message}" }
          - Script: { code: " reply:='done' " }
          - NaughtyNav2Node
blackboard: { ros_node: nav2_shouldnt_do_this }
mocks:
  say_message: [{ script: "message == 'hello world'" }]
  say_reply: [{ script: "message == 'done'" }]
  NaughtyNav2Node: [{ script: "ros_node == 'nav2_shouldnt_do_this'" }]
expect:
  status: success
  steps: 1
  calls: { say_message: 1, say_reply: 1, NaughtyNav2Node: 1 }
  blackboard: { reply: done }

# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, SubtreeNav2_Issue724).
# NaughtyNav2Node reads `ros_node` from its own scope without a port, as the
# test's node does; each level remaps the entry to its parent explicitly.
description: "A leaf three explicitly remapped subtree levels down reads the root's entry under the remapped name."
inline:
  main: Tree1
  trees:
    Tree1:
      root:
        Sequence:
          - SubTree: { id: Tree2, ros_node: "{ros_node}" }
    Tree2:
      ports: { ros_node: { type: string } }
      root: { SubTree: { id: Tree3, ros_node: "{ros_node}" } }
    Tree3:
      ports: { ros_node: { type: string } }
      root: { SubTree: { id: Talker, ros_node: "{ros_node}" } }
    Talker:
      ports: { ros_node: { type: string } }
      root:
        Sequence:
          - NaughtyNav2Node
blackboard: { ros_node: nav2_shouldnt_do_this }
mocks:
  NaughtyNav2Node: [{ script: "ros_node == 'nav2_shouldnt_do_this'" }]
expect:
  status: success
  steps: 1
  calls: { NaughtyNav2Node: 1 }

# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, DefaultInput).
# The test's node is a tree with the same ports and defaults (its Point2D a mapping);
# it checks what it read and copies the point out so the expectation sees it.
description: Inputs the node does not bind read their declared defaults, an int, a string and a point.
inline:
  main: Main
  trees:
    DefaultTestAction:
      ports:
        answer: { type: int, default: 42 }
        greeting: { type: string, default: hello }
        pos: { type: Point2D, default: { x: 1, y: 2 } }
        pos_read: { type: Point2D, direction: output }
      root:
        Sequence:
          - ScriptCondition: { code: "answer == 42 && greeting == 'hello'" }
          - SetBlackboard: { output_key: "{pos_read}", value: "{pos}" }
    Main:
      root:
        DefaultTestAction: { pos_read: "{pos}" }
expect:
  status: success
  blackboard: { pos: { x: 1, y: 2 } }

# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, StaticStringQueue).
description: "LoopString pops hello;world;test in order."
inline:
  trees:
    Main:
      root:
        LoopString: { queue: "hello;world;test", value: "{val}", child: RecordStringValue }
blackboard: { n: 0 }
mocks:
  # Fails (and so fails the loop) unless the n-th value is the n-th word.
  RecordStringValue: [{script: "n := n + 1; (n == 1 && val == 'hello') || (n == 2 && val == 'world') || (n == 3 && val == 'test')"}]
expect:
  status: success
  calls: { RecordStringValue: 3 }
  blackboard: { n: 3, val: test }

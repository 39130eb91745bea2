# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, StaticIntQueue).
description: "LoopInt pops 1;2;3;4;5 into value, one element a tick, and succeeds when the queue is empty."
inline:
  trees:
    Main:
      root:
        LoopInt: { queue: "1;2;3;4;5", value: "{val}", child: RecordIntValue }
blackboard: { sum: 0 }
mocks:
  # Records the values in order: sum becomes 12345.
  RecordIntValue: [{script: "sum := sum * 10 + val"}]
expect:
  status: success
  ticks: 6
  calls: { RecordIntValue: 5 }
  blackboard: { sum: 12345, val: 5 }

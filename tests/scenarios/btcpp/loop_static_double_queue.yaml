# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, StaticDoubleQueue).
description: "LoopDouble pops 1.5;2.5;3.5 in order."
inline:
  trees:
    Main:
      root:
        LoopDouble: { queue: "1.5;2.5;3.5", value: "{val}", child: RecordDoubleValue }
blackboard: { sum: 0.0 }  # a real: the entry keeps the kind of its first value
mocks:
  # ((1.5 * 10 + 2.5) * 10 + 3.5) = 178.5 only in this order.
  RecordDoubleValue: [{script: "sum := sum * 10 + val"}]
expect:
  status: success
  calls: { RecordDoubleValue: 3 }
  blackboard: { sum: 178.5 }

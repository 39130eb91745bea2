# Ported from BehaviorTree.CPP tests/gtest_loop.cpp, TEST(LoopNode, BoolQueue).
description: "LoopBool pops true;false;true in order."
inline:
  trees:
    Main:
      root:
        LoopBool: { queue: "true;false;true", value: "{val}", child: RecordBoolValue }
blackboard: { bits: 0 }
mocks:
  # The bits in order: 0b101.
  RecordBoolValue: [{script: "bits := bits * 2 + (val ? 1 : 0)"}]
expect:
  status: success
  calls: { RecordBoolValue: 3 }
  blackboard: { bits: 5 }

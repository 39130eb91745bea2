# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, LoopNodeAcceptsVector_Issue969).
# ProduceVectorDouble is a mock writing its output; CollectDouble folds the values into `sum`.
description: LoopDouble iterates over a list another node wrote to an entry.
inline:
  trees:
    MainTree:
      root:
        Sequence:
          - ProduceVectorDouble: { numbers: "{nums}" }
          - LoopDouble:
              queue: "{nums}"
              value: "{val}"
              child: { CollectDouble: { value: "{val}" } }
blackboard: { sum: 0.0 }
mocks:
  ProduceVectorDouble: [{ success: { outputs: { numbers: [10.0, 20.0, 30.0] } } }]
  # ((10 * 10 + 20) * 10 + 30) = 1230 only in this order.
  CollectDouble: [{ script: "sum := sum * 10 + val" }]
expect:
  status: success
  calls: { CollectDouble: 3 }
  blackboard: { sum: 1230 }

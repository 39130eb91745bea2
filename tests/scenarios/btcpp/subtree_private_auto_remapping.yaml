# From BehaviorTree.CPP 4.10, tests/gtest_subtree.cpp, TEST(SubTree, PrivateAutoRemapping).
# PrintToConsole is a mock that reads its message as an expectation would.
description: With _autoremap, an entry whose name starts with '_' stays in the subtree; reading it outside fails.
inline:
  main: MainTree
  trees:
    Subtree:
      root:
        Sequence:
          - SetBlackboard: { output_key: public_value, value: hello }
          - SetBlackboard: { output_key: _private_value, value: world }
    MainTree:
      root:
        Sequence:
          - SubTree: { id: Subtree, _autoremap: true }
          - PrintToConsole: { message: "{public_value}" }
          - PrintToConsole: { message: "{_private_value}" }
mocks:
  # One outcome per start: the first print reads public_value, the second _private_value.
  PrintToConsole: [{ script: "public_value == 'hello'" }, { script: "_private_value == 'world'" }]
expect:
  status: failure
  calls: { PrintToConsole: 2 }
  blackboard: { public_value: hello, _private_value: null }

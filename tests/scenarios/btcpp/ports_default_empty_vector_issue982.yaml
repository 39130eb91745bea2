# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, DefaultEmptyVector_Issue982).
# The test's node is a tree with the same port; it copies what it read out and
# loops over it, so an empty list (not a text such as "json:[]") is what it saw.
description: "A list port whose default is the empty list reads an empty list."
inline:
  main: Main
  trees:
    ActionWithDefaultEmptyVector:
      ports:
        string_vector: { type: list, default: [] }
        seen: { type: list, direction: output }
      root:
        Sequence:
          - SetBlackboard: { output_key: "{seen}", value: "{string_vector}" }
          - LoopString: { queue: "{string_vector}", value: "{s}", child: Element }
    Main:
      root:
        ActionWithDefaultEmptyVector: { seen: "{result}" }
mocks: { Element: [success] }
expect:
  status: success
  calls: { Element: 0 }
  blackboard: { result: [] }

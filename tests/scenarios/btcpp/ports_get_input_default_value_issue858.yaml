# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, GetInputDefaultValue_Issue858).
# The test's node is a tree with the same ports; it copies what it read to `result`.
description: An input the node does not bind reads its declared default.
inline:
  main: Main
  trees:
    ActionWithDefaultPort:
      ports:
        log_name: { type: string, default: my_default_logger }
        message: { type: string }
        result: { type: string, direction: output }
      root:
        Script: { code: "result := log_name" }
    Main:
      root:
        ActionWithDefaultPort: { message: hello, result: "{result}" }
expect:
  status: success
  blackboard: { result: my_default_logger }

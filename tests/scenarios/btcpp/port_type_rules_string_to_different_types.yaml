# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToDifferentTypes).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# A string entry feeds typed readers, which convert the text: an int reader
# (LoopInt's queue, see StringToInt_ViaConvertFromString) and a float output.
description: "An entry a string port created is read as 42 by an int reader and stored as 42 by a float output."
inline:
  main: Main
  trees:
    NodeWithStringPorts:
      ports: { input: { type: string }, output: { type: string, direction: output } }
      root: { Script: { code: "output := input" } }
    NodeWithDoublePorts:
      ports: { input: { type: float }, output: { type: float, direction: output } }
      root: { Script: { code: "output := input" } }
    Main:
      root:
        Sequence:
          - NodeWithStringPorts: { input: "42", output: "{value}" }
          - LoopInt: { queue: "{value}", value: "{test_int}", child: AlwaysSuccess }
          - NodeWithDoublePorts: { input: "{value}", output: "{test_double}" }
expect:
  status: success
  blackboard: { value: "42", test_int: 42, test_double: 42.0 }

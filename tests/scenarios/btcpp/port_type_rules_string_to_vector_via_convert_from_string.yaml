# From BehaviorTree.CPP 4.10, tests/gtest_port_type_rules.cpp, TEST(PortTypeRules, StringToVector_ViaConvertFromString).
# The test's C++ nodes are trees with the same typed ports here, whose script does
# what the node's tick does.
# A deliberate difference (README, BehaviorTree.CPP trees): a list port takes a YAML
# list; the text "1.0;2.0;3.0" is read as a list only by the loops' queue, as here.
description: "The text '1.0;2.0;3.0' is read as three reals by a reader of reals."
inline:
  main: Main
  trees:
    NodeWithVectorPorts:
      ports: { input: { type: any } }
      root:
        LoopDouble:
          queue: "{input}"
          value: "{x}"
          child: { Script: { code: "@result := @result .. x .. ';'" } }
    Main:
      root:
        NodeWithVectorPorts: { input: "1.0;2.0;3.0" }
blackboard: { result: "" }
expect:
  status: success
  blackboard: { result: "1.000000;2.000000;3.000000;" }

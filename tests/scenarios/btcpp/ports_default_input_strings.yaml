# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, DefaultInputStrings).
# The test's node is a tree with the same ports; a default "{msg}" names the
# caller's entry msg, "{=}" the caller's entry named like the port.
description: "An input bound by the call reads that; unbound ones read their defaults: a literal, the entry {msg}, the entry {=}."
inline:
  main: Main
  trees:
    NodeWithDefaultStrings:
      ports:
        input: { type: string }
        msgA: { type: string, default: hello }
        msgB: { type: string, default: "{msg}" }
        msgC: { type: string, default: "{=}" }
      root:
        ScriptCondition:
          code: "input == 'from XML' && msgA == 'hello' && msgB == 'ciao' && msgC == 'hola'"
    Main:
      root:
        NodeWithDefaultStrings: { input: from XML }
blackboard: { msg: ciao, msgC: hola }
expect:
  status: success

# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, SubtreeStringInput_StringVector).
# The test's node reads a std::vector<std::string> port written "hello;world;with spaces".
# jamb's lists are YAML lists: a list port takes [hello, world, with spaces]; the
# text form is read as a list by the loops (LoopString here). A deliberate
# difference, in the README's BehaviorTree.CPP section. Both calls collect what they read.
description: "A list of strings reaches a node as three strings, from BehaviorTree.CPP's 'a;b;c' text and from a YAML list."
inline:
  main: Main
  trees:
    ActionVectorStringIn:
      ports: { states: { type: any } }
      root:
        LoopString:
          queue: "{states}"
          value: "{state}"
          child: { Script: { code: "@states_read := @states_read .. state .. '|'" } }
    ActionVectorListIn:
      ports: { states: { type: list } }
      root:
        LoopString:
          queue: "{states}"
          value: "{state}"
          child: { Script: { code: "@list_read := @list_read .. state .. '|'" } }
    Main:
      root:
        Sequence:
          - ActionVectorStringIn: { states: "hello;world;with spaces" }
          - ActionVectorListIn: { states: [hello, world, with spaces] }
blackboard: { states_read: "", list_read: "" }
expect:
  status: success
  blackboard: { states_read: "hello|world|with spaces|", list_read: "hello|world|with spaces|" }

# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, CompareWithNegativeNumber_Issue832):
# comparisons with a negative literal, and `_failureIf="A!=-1"` failing a node.
description: A comparison with a negative number, in a script and in a precondition.
inline:
  trees:
    Main:
      root:
        Sequence:
          - ScriptCondition: { code: "A:=0; A!=-1" }
          - Inverter: { ScriptCondition: { code: "A:=-1; A!=-1" } }
          - Inverter: { ScriptCondition: { code: "A:=0; A==-1" } }
          - ScriptCondition: { code: "A:=0; A>-1" }
          - Inverter: { ScriptCondition: { code: "A:=0; A<-1" } }
          - Script: { code: " A:=0 " }
          - AlwaysSuccess: { _failureIf: "A!=-1" }
expect:
  status: failure
  blackboard: { A: 0 }

# Ported from BehaviorTree.CPP tests/gtest_enums.cpp, TEST(Enums, SubtreeRemapping).
# PrintEnum (which only needs its input) checks the entry against the enum it should hold.
description: "An enum passed into a subtree as a literal port is written back through a remapped port by an _onFailure script."
enums: [NO_FAULT, LOW_BATTERY]
inline:
  main: MainTree
  trees:
    MainTree:
      root:
        Sequence:
          - Script: { code: " fault_status := NO_FAULT " }
          - PrintEnum: { name: print_before, enum: "{fault_status}" }
          - FailsafeCheck: { health: false, trigger_fault_status: LOW_BATTERY, fault_status: "{=}" }
          - PrintEnum: { name: print_after, enum: "{fault_status}" }
    FailsafeCheck:
      ports:
        health: { type: bool }
        trigger_fault_status: { type: string }
        fault_status: { type: string }
      root:
        ForceSuccess:
          IsHealthOk: { health: "{health}", _onFailure: "fault_status = trigger_fault_status" }
mocks:
  PrintEnum: [failure]   # each instance below has its own mock
  print_before: [{script: "fault_status == NO_FAULT"}]
  print_after: [{script: "fault_status == LOW_BATTERY"}]
  IsHealthOk: [{script: "health"}]
expect:
  status: success
  blackboard: { fault_status: LOW_BATTERY }

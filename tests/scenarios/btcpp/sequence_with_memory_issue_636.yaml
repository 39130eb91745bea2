# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST(SequenceWithMemoryTest, Issue_636).
# The test calls tickOnce until success; five calls it takes.
run_ticks: 5
description: "A failing condition is retried on the next tick without re-running the children before it."
inline:
  trees:
    Main:
      root:
        SequenceWithMemory:
          - Script: { code: " var := 0 " }
          - TestA
          - ScriptCondition: { code: "var+=1; var >= 5" }
          - TestB
          - TestC
mocks:
  TestA: [success]
  TestB: [success]
  TestC: [success]
expect:
  status: success
  step_statuses: [failure, failure, failure, failure, success]
  calls: { TestA: 1, TestB: 1, TestC: 1 }
  blackboard: { var: 5 }

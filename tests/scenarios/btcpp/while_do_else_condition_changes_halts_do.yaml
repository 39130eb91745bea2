# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionChanges_HaltsDo).
# There TestA succeeds on its first tick, so the halt the name promises never happens; here
# TestA keeps running, so the condition turning false on the second tick must halt it.
description: "The condition succeeds, then fails: the running do branch is halted and the else branch runs."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [ToggleCondition2, TestA, TestB]
mocks:
  ToggleCondition2: [success, failure]
  TestA: [running]
  TestB: [success]
expect:
  status: success
  statuses: [running, success]
  calls: { TestA: 1, TestB: 1 }
  halted: { TestA: 1 }
  order: [TestA, TestB]

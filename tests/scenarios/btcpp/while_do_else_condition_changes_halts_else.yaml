# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, ConditionChanges_HaltsElse).
# There TestB succeeds on its first tick, so the halt the name promises never happens; here
# TestB keeps running, so the condition turning true on the second tick must halt it.
description: "The condition fails, then succeeds: the running else branch is halted and the do branch runs."
inline:
  trees:
    Main:
      root:
        WhileDoElse: [ToggleCondition, TestA, TestB]
mocks:
  ToggleCondition: [failure, success]
  TestA: [success]
  TestB: [running]
expect:
  status: success
  statuses: [running, success]
  calls: { TestA: 1, TestB: 1 }
  halted: { TestB: 1 }
  order: [TestB, TestA]

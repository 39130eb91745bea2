# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Issue585).
# The test's node is a coroutine action; any leaf shows the same: a skipped node is never ticked.
description: "A node whose _skipIf is true is not ticked at all, and the Sequence still succeeds."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "A:=1" }
          - CoroTest: { _skipIf: "A==1" }
mocks:
  CoroTest: [{running: 10, then: success}]
expect:
  status: success
  ticked: { CoroTest: 0 }

# Ported from BehaviorTree.CPP tests/gtest_if_then_else.cpp, TEST_F(IfThenElseTest, HaltBehavior).
# The test halts the tree and runs it again; here a Timeout halts the node while its then branch
# runs, and Repeat (over ForceSuccess) runs it again.
description: "Halted while its then branch runs, the node starts over from its condition when ticked again, and the then branch runs again."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            ForceSuccess:
              Timeout: { msec: 10, child: { IfThenElse: [CountCondition, TestA, TestB] } }
mocks:
  CountCondition: [success]
  TestA: [running, success]
  TestB: [success]
expect:
  status: success
  calls: { CountCondition: 2, TestA: 2, TestB: 0 }
  halted: { TestA: 1 }

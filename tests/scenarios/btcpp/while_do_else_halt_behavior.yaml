# Ported from BehaviorTree.CPP tests/gtest_while_do_else.cpp, TEST_F(WhileDoElseTest, HaltBehavior).
# The test halts the tree and runs it again; here a Timeout halts the node while its do branch
# runs, and Repeat (over ForceSuccess) runs it again.
description: "Halted while its do branch runs, the node starts over from its condition when ticked again, and the do branch runs again."
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            ForceSuccess:
              Timeout: { msec: 10, child: { WhileDoElse: [CountCondition, TestA, TestB] } }
mocks:
  CountCondition: [success]
  TestA: [running, success]
  TestB: [success]
expect:
  status: success
  calls: { CountCondition: 2, TestA: 2, TestB: 0 }
  halted: { TestA: 1 }

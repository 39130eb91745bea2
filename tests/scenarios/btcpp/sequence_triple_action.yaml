# Ported from BehaviorTree.CPP tests/gtest_sequence.cpp, TEST_F(SequenceTripleActionTest, TripleAction).
description: "Two async actions around a sync one: each runs once, in order, and the sequence succeeds."
inline:
  trees:
    Main:
      root:
        Sequence: [Condition, Action1, Action2, Action3]
mocks:
  Condition: [success]
  Action1: [{running: 30, then: success}]
  Action2: [success]
  Action3: [{running: 30, then: success}]
expect:
  status: success
  ticked: { Condition: 1 }
  calls: { Action1: 1, Action2: 1, Action3: 1 }
  order: [Condition, Action1, Action2, Action3]
  steps: 61

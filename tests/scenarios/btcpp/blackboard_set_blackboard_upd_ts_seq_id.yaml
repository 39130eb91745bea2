# From BehaviorTree.CPP 4.10, tests/gtest_blackboard.cpp, TEST(BlackboardTest, SetBlackboard_Upd_Ts_SeqId).
# The test reads the entry's sequence_id before and after; here one WasEntryUpdated sees it grow
# on each cycle (jamb has no time stamp per entry).
description: Every write, by a script or by SetBlackboard, bumps the entry's sequence number.
inline:
  trees:
    MainTree:
      root:
        Sequence:
          - Script: { code: "other_point:=first_point" }
          - Repeat:
              num_cycles: 2
              child:
                Sequence:
                  - WasEntryUpdated: { entry: other_point }
                  - Sleep: { msec: 5 }
                  - SetBlackboard: { value: "{second_point}", output_key: other_point }
blackboard: { first_point: { x: 2, y: 2 }, second_point: { x: 3, y: 3 } }
expect:
  status: success
  blackboard: { other_point: { x: 3, y: 3 } }

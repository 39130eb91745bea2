description: >
  After a slip every re-grasp misses: each of the four recoveries tries four grasps, the
  five opening attempts are used up, and the mission fails with the reason of the last fault.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  Unlatch: [success]
  UpdateModel: [success]
  IsDoorOpen: [{ script: "opening >= target" }]
  Retreat: [success]
  RecordSemanticMap: [success]
  FeelCloser: [success]
  Grasp: [success, { failure: GraspMissed }]
  IsHolding: [success, success, { failure: NotHolding }]
  OpenWithTSR: [{ failure: GripperSlipped }]
expect:
  status: failure
  calls: { Grasp: 17, OpenWithTSR: 1, Unlatch: 1, RecordSemanticMap: 0 }
  blackboard: { last_failure: GraspMissed }

description: >
  A slip during the second step: losing the handle ends the stepping loop at once, the
  hand opens and backs out, the handle is detected and grasped again where the door now is,
  and stepping resumes from the opening reached (0.5 rad) without unlatching again.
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
  Grasp: [success]
  IsHolding: [success, success, success, { failure: NotHolding }, { failure: NotHolding }, success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }, { failure: GripperSlipped }, { script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { DetectDoor: 3, Grasp: 2, Unlatch: 1, OpenWithTSR: 4, Release: 4, RecordSemanticMap: 1 }
  blackboard: { opening: 1.5 }

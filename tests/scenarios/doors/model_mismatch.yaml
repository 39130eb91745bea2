description: >
  A model mismatch on the second step: the learner is told (UpdateModel with mismatch)
  and the next step follows the next hypothesis; the mission goes on without re-grasping.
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
  IsHolding: [success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }, { failure: ModelMismatch }, { script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { DetectDoor: 2, Grasp: 1, OpenWithTSR: 4, UpdateModel: 4 }
  blackboard: { opening: 1.5 }

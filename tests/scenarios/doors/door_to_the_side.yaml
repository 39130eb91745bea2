description: >
  The wanted door is not ahead: the search finds it on the second look (to the left),
  computes where to stand and drives there before grasping.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [{ failure: NoDoorFound }, success]
  ApproachDoor: [success]
  MoveBase: [success]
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
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { LookAt: 3, DetectDoor: 3, ApproachDoor: 1, MoveBase: 1, Grasp: 1 }

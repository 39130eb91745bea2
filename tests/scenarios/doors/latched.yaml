description: A latch neither wrist turn releases ends the mission with Latched before any opening step.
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
  Unlatch: [{ failure: Latched }]
  OpenWithTSR: [success]
expect:
  status: failure
  calls: { Unlatch: 1, OpenWithTSR: 0 }
  blackboard: { last_failure: Latched }

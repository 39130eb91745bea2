description: >
  A second slip while unlatching ends the mission with GripperSlipped: the unlatch slip
  recovery is taken once.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  UpdateModel: [success]
  IsDoorOpen: [{ script: "opening >= target" }]
  Retreat: [success]
  RecordSemanticMap: [success]
  FeelCloser: [success]
  Grasp: [success]
  IsHolding: [success]
  Unlatch: [{ failure: GripperSlipped }, { failure: GripperSlipped }, success]
  OpenWithTSR: [success]
expect:
  status: failure
  calls: { Unlatch: 2, Grasp: 2, OpenWithTSR: 0 }
  blackboard: { last_failure: GripperSlipped }

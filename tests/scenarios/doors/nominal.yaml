description: >
  The door tree without faults - an unknown door found straight ahead, one grasp, unlatching, three opening
  steps of 0.5 rad to the 1.4 rad target, each followed by a model update, then release,
  retreat and recording.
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
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { DetectDoor: 2, Grasp: 1, Unlatch: 1, OpenWithTSR: 3, UpdateModel: 3, Retreat: 1, RecordSemanticMap: 1 }
  blackboard: { opening: 1.5 }

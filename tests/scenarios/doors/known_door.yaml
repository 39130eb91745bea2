description: >
  A known door - the semantic map's stored model becomes the first hypothesis and its
  stored handle position is where the robot looks.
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
  RecallDoor:
    - success: { outputs: { prior: { model: revolute, radius: 0.8 }, handle_position: [3.9, 0.3, 1.0] } }
  Grasp: [success]
  IsHolding: [success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { RecallDoor: 1, Grasp: 1, Release: 2, OpenWithTSR: 3 }
  blackboard: { stored_handle: [3.9, 0.3, 1.0] }

description: No door in view - the search looks ahead, left and right, the grasp subtree looks four more times (four head tilts), and the mission fails with NoDoorFound.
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
  DetectDoor: [{ failure: NoDoorFound }]
  Grasp: [success]
  IsHolding: [success]
  OpenWithTSR: [success]
expect:
  status: failure
  calls: { DetectDoor: 7, LookAt: 7, Grasp: 0, Unlatch: 0 }
  blackboard: { last_failure: NoDoorFound }

description: >
  A door that resists both the pull and the push (locked) - the mission fails with
  DoorBlocked before any opening step, and nothing is recorded as opened.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  Unlatch: [{ failure: DoorBlocked }]
  UpdateModel: [success]
  IsDoorOpen: [success]
  Retreat: [success]
  OpenWithTSR: [success]
  FeelCloser: [success]
  RecordSemanticMap: [success]
  Grasp: [success]
  IsHolding: [success]
expect:
  status: failure
  calls: { Unlatch: 1, OpenWithTSR: 0, RecordSemanticMap: 0 }

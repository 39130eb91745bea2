description: >
  The door runs out of the image at its side, and from the middle of the door the
  detector does not recognise it: the grasp subtree looks as before and detects again,
  instead of spending a grasp attempt.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success, { script: "door_cut = true" }, { failure: NoDoorFound }, success]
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
  calls: { LookAt: 4, DetectDoor: 4, EstimateGrasp: 1, Grasp: 1, Retreat: 1 }

description: >
  A door that pulls itself shut: once the target opening is reached the wrist feels the
  pull, and the tree ends holding the door open - no Release, no Retreat - and records the
  door as self-closing.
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
  FeelCloser: [{ script: "self_closing = true" }]
  Grasp: [success]
  IsHolding: [success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  # The two releases open the hand before the grasp; none comes after the opening.
  calls: { OpenWithTSR: 3, FeelCloser: 1, Release: 1, Retreat: 0, RecordSemanticMap: 1 }
  blackboard: { opening: 1.5, self_closing: true, holding_open: true }

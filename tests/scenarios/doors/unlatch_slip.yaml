description: >
  A slip while unlatching opens the hand, backs out, grasps the handle again where it was
  estimated and unlatches once more before the opening steps.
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
  Unlatch: [{ failure: GripperSlipped }, success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { Unlatch: 2, Grasp: 2, EstimateGrasp: 2, OpenWithTSR: 3, RecordSemanticMap: 1 }

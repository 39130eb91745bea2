description: >
  A missed grasp backs the hand out and grasps again with a pose re-estimated from a
  fresh frame (GraspHandle's retry).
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
  Grasp: [{ failure: GraspMissed }, success]
  IsHolding: [success]
  OpenWithTSR: [{ script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { DetectDoor: 3, EstimateGrasp: 2, Grasp: 2, Retreat: 2, OpenWithTSR: 3 }

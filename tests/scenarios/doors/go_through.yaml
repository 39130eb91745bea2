description: >
  Going through a pushed room door - the door is opened (walking with it), the arm folded,
  a path planned through the doorway with the direction the wrist found, and driven.
tree: ../../../trees/go_through.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  Unlatch: [{ script: "opens = 'push'; true" }]
  UpdateModel: [success]
  IsDoorOpen: [{ script: "opening >= target" }]
  Retreat: [success]
  OpenWithTSR: [{ script: "opening = walk_with_door ? opening + 0.5 : opening; walk_with_door" }]
  FeelCloser: [success]
  RecordSemanticMap: [success]
  Grasp: [success]
  IsHolding: [success]
  # Fails unless it is told the door was pushed.
  PlanThroughDoor: [{ script: "opens == 'push'" }]
  FollowPath: [success]
expect:
  status: success
  calls: { OpenWithTSR: 3, Release: 2, Retreat: 2, PlanThroughDoor: 1, FollowPath: 1 }

description: >
  The door runs out of the image at its side (a wide door seen from near its hinge), so
  its handle may be out of view: the grasp subtree turns the head to the middle of the
  door and detects again before estimating the grasp.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  # The search's look, the grasp's first look (the door box reaches the edge), the look
  # from the middle of the door.
  DetectDoor: [success, { script: "door_cut = true" }, success]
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
  calls: { LookAt: 3, DetectDoor: 3, EstimateGrasp: 1, Grasp: 1 }
  order: [DetectDoor, DetectDoor, LookAt, DetectDoor, EstimateGrasp]

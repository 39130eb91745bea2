description: >
  A door the semantic map knows opens by pushing - RecallDoor hands the direction on, so
  Unlatch pushes first and the steps push from the start.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor:
    - success: { outputs: { prior: { model: revolute, radius: 0.8 }, handle_position: [3.9, 0.3, 1.0], opens: push } }
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  # Fails unless it is told to push first.
  Unlatch: [{ script: "opens == 'push'" }]
  UpdateModel: [success]
  IsDoorOpen: [{ script: "opening >= target" }]
  Retreat: [success]
  OpenWithTSR: [{ script: "opening = opens == 'push' ? opening + 0.5 : opening; opens == 'push'" }]
  FeelCloser: [success]
  RecordSemanticMap: [{ script: "opens == 'push'" }]
  Grasp: [success]
  IsHolding: [success]
expect:
  status: success
  calls: { RecallDoor: 1, Unlatch: 1, OpenWithTSR: 3, RecordSemanticMap: 1 }
  blackboard: { opens: push, stored_handle: [3.9, 0.3, 1.0] }

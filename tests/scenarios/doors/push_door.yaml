description: >
  A door that opens away from the robot - Unlatch finds it resists the pull and gives way to
  a push, and every step after it, the closer's feel and the semantic map are told so.
tree: ../../../trees/open_door.yaml
mocks:
  RecallDoor: [{ failure: UnknownDoor }]
  LookAt: [success]
  DetectDoor: [success]
  EstimateGrasp: [success]
  Release: [success]
  ReachIK: [success]
  # Unlatch is asked with nothing known (the empty direction), and answers push.
  Unlatch: [{ script: "asked_unknown := opens == ''; opens = 'push'; asked_unknown" }]
  UpdateModel: [success]
  IsDoorOpen: [{ script: "opening >= target" }]
  Retreat: [success]
  # Each of these fails unless it was handed the push.
  OpenWithTSR: [{ script: "opening = opens == 'push' ? opening + 0.5 : opening; opens == 'push'" }]
  FeelCloser: [{ script: "opens == 'push'" }]
  RecordSemanticMap: [{ script: "opens == 'push'" }]
  Grasp: [success]
  IsHolding: [success]
expect:
  status: success
  calls: { Unlatch: 1, OpenWithTSR: 3, FeelCloser: 1, RecordSemanticMap: 1, Retreat: 1 }
  blackboard: { opens: push, opening: 1.5 }

description: >
  Asked not to keep a self-closing door open (keep_open false), the tree lets go and backs
  out, records the door, and fails with DoorClosesByItself: it never reports an open door
  that is swinging shut.
inline:
  include: [../../../trees/open_door.yaml]
  main: LetGo
  trees:
    LetGo:
      root:
        OpenDoor: { keep_open: false }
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
  status: failure
  calls: { OpenWithTSR: 3, FeelCloser: 1, Release: 2, Retreat: 1, RecordSemanticMap: 1 }
  blackboard: { last_failure: DoorClosesByItself }

description: >
  A Timeout around the door tree fails when its time is up, counted in the tree's time:
  virtual time here (100 ms a tick), the robot's time on the robot and in the simulator.
  Each opening step runs 2 s (20 ticks); the 5 s bound halts the mission in its third step.
tick_ms: 100
inline:
  include: [../../../trees/open_door.yaml]
  main: Bounded
  trees:
    Bounded:
      root:
        Timeout: { msec: 5000, child: { OpenDoor: {} } }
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
  Grasp: [success]
  IsHolding: [success]
  OpenWithTSR: [{ running: 20, then: { script: "opening = opening + 0.5" } }]
expect:
  status: failure
  ticks: 51
  calls: { OpenWithTSR: 3, UpdateModel: 2, Release: 1, Retreat: 0, RecordSemanticMap: 0 }
  halted: { OpenWithTSR: 1 }

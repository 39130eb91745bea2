description: >
  Opening steps the arm cannot reach from where the robot stands use up the stepping loop;
  the hand then lets go, backs out, grasps the handle again from the new stance (instead of
  stepping again from the same one) and the opening goes on from where it was.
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
  Grasp: [success]
  IsHolding: [success]
  # The loop's 40 steps all fail to reach: the handle is out of the arm's reach from here.
  OpenWithTSR: [{ script: "opening = opening + 0.5" }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { failure: IkUnreachable }, { script: "opening = opening + 0.5" }]
expect:
  status: success
  calls: { Grasp: 2, Retreat: 2, Unlatch: 1, OpenWithTSR: 43, RecordSemanticMap: 1 }
  blackboard: { opening: 1.5 }

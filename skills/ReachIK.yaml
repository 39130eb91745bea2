name: ReachIK
description: Moves the hand to a target pose with whole-body inverse kinematics (arm first, base when the arm cannot reach), within joint limits.
ports:
  target: { type: Pose }
  standoff_m: { type: float, default: 0.0, description: stop this far back along the target's approach axis }
failures:
  IkUnreachable: no configuration within joint limits reaches the target
  GripperSlipped: a held handle slipped during the motion
  ControllerRejected: the trajectory was refused or aborted by the controller

name: ReachIK
description: Moves the hand to a target pose with whole-body inverse kinematics (arm first, base when the arm cannot reach), checking joint limits and collisions.
ports:
  target: { type: Pose }
  standoff_m: { type: float, default: 0.0, description: stop this far back along the target's approach axis }
parameters:
  position_tolerance_m: { type: float, default: 0.001 }
  rotation_tolerance_rad: { type: float, default: 0.01 }
  max_duration_s: { type: float, default: 20.0 }
failures:
  IkUnreachable: no collision-free configuration within joint limits reaches the target
  ControllerRejected: the trajectory was refused or aborted by the controller
